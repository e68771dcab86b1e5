// The run's record, one row per control cycle, in the drives' own time (CiA 402's following error
// 0x60F4 compares the two at the same instant): the set-point each drive applied at the cycle's
// SYNC0 and the position its encoder read then, both in counts; after the physics has run the
// cycle, what each drive reports (statusword, following error, error code) and each drive's first
// fault.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "bench.hpp"
#include "mrtsltp/sim/control/simulation.hpp"

namespace mrtsltp::sim {

class Recorder {
 public:
  Recorder(RunRecord& record, std::size_t max_cycles);

  // Before the physics steps: the drives' set-points and encoder positions, in counts.
  void sample_sync(Bench& bench);
  // After it: the drives' reports, their first faults, and the whole row at time t with the
  // controller's preset. Returns whether every joint is at rest.
  bool finish_row(double t, const Eigen::VectorXd& preset, Bench& bench);
  // The controller's own fault: buffer 3 ran empty at t.
  void underrun(double t) { record_.faults.push_back({t, -1, 0, FaultKind::Underrun}); }

 private:
  RunRecord& record_;
  robot::Vector6d command_, actual_;
};

}  // namespace mrtsltp::sim
