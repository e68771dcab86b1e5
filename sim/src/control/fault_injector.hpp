// A scenario's injected faults, each applied once at its time: a joint blocked for good, the bus
// losing its frames for a while, the planning task stalled for a while.
#pragma once

#include <vector>

#include "bench.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

class FaultInjector {
 public:
  FaultInjector(const std::vector<FaultInjection>& faults, double period)
      : faults_(faults), injected_(faults.size(), false), period_(period) {}

  // Applies every fault due at cycle time t (within half a period) not applied yet.
  void inject_due(double t, Bench& bench);
  // False while a stall of the planning task holds at t.
  bool planner_runs(double t) const { return t >= planner_stalled_until_ - 0.5 * period_; }

 private:
  const std::vector<FaultInjection>& faults_;
  std::vector<bool> injected_;
  double period_;
  double planner_stalled_until_ = -1;
};

}  // namespace mrtsltp::sim
