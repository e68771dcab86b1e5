// When a run ends: after the path is done (or a stop holds, or a fault stopped it) once the robot
// has been at rest for kRestCycles cycles; a fault's controlled stop is given kFaultSettleS at
// most.
#pragma once

#include <optional>

#include "mrtsltp/sim/control/simulation.hpp"

namespace mrtsltp::sim {

class EndDetector {
 public:
  static constexpr int kRestCycles = 20;        // consecutive cycles at rest that end the run
  static constexpr double kFaultSettleS = 2.0;  // s

  bool faulted() const { return faulted_; }
  // The first fault, at t: the motion ends in a controlled stop.
  void fault_at(double t) {
    faulted_ = true;
    fault_time_ = t;
  }
  // After the cycle at t: how the run ended, if it did. `done`: the controller has sent the whole
  // path (or a stop holds); `stopped`: a stop command holds.
  std::optional<RunEnd> check(double t, bool at_rest, bool done, bool stopped) {
    const bool settling = faulted_ || done;
    rest_cycles_ = settling && at_rest ? rest_cycles_ + 1 : 0;
    if (rest_cycles_ < kRestCycles && !(faulted_ && t - fault_time_ > kFaultSettleS))
      return std::nullopt;
    return faulted_ ? RunEnd::Fault : stopped ? RunEnd::Stopped : RunEnd::Finished;
  }

 private:
  bool faulted_ = false;
  double fault_time_ = 0;
  int rest_cycles_ = 0;
};

}  // namespace mrtsltp::sim
