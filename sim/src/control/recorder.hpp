// The run's record, one row per control cycle, in the drives' own time: the set-point each drive
// applied at the cycle's SYNC0, the position its encoder read then, both in counts, and the load
// side. After the physics has run the cycle, the
// torques it applied, what each drive reports (statusword, following error, error code) and each
// drive's first fault.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "bench.hpp"
#include "mrtsltp/sim/control/simulation.hpp"

namespace mrtsltp::sim {

class Recorder {
 public:
  // The bench is up: its drives give their torque limits.
  Recorder(RunRecord& record, std::size_t max_cycles, Bench& bench);

  // Before the physics steps: the drives' demands for this instant and encoder positions, in
  // counts, and the load side.
  void sample_sync(Bench& bench);
  // After it: the drives' reports, their first faults, and the whole row at time t with the
  // controller's preset. Returns whether every joint is at rest.
  bool finish_row(double t, const Eigen::VectorXd& preset, Bench& bench);
  // Whether the set-points the drives applied in the last row are `preset`, to the count: the
  // controller's latest preset has got through the bus's output delay.
  bool executes(const Eigen::VectorXd& preset, const Bench& bench) const;
  // The controller's own fault: buffer 3 ran empty at t.
  void underrun(double t) { record_.faults.push_back({t, -1, 0, FaultKind::Underrun}); }
  // MuJoCo's instability warning at t: the physics is no longer valid, the run ends there.
  void diverged(double t) { record_.faults.push_back({t, -1, 0, FaultKind::PhysicsDiverged}); }
  // After a run cut short by an exception: finish_row appends a cycle's columns one by one, so
  // should one of them have thrown, only the cycles every column has are kept (and the planned
  // cycles among them).
  static void keep_whole_cycles(RunRecord& record);

 private:
  RunRecord& record_;
  robot::Vector6d command_, actual_, load_;
};

}  // namespace mrtsltp::sim
