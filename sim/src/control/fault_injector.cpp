#include "fault_injector.hpp"

#include <cmath>
#include <cstdint>

namespace mrtsltp::sim {

void FaultInjector::inject_due(double t, Bench& bench) {
  for (std::size_t f = 0; f < faults_.size(); ++f) {
    const FaultInjection& fault = faults_[f];
    if (injected_[f] || fault.time_s > t + 0.5 * period_) continue;
    injected_[f] = true;
    if (fault.kind == FaultInjection::Kind::BlockJoint) bench.axis(fault.axis).block();
    if (fault.kind == FaultInjection::Kind::LoseFrames) {
      bench.master().lose_frames(
          static_cast<std::uint64_t>(std::lround(fault.duration_s / period_)));
    }
    if (fault.kind == FaultInjection::Kind::StallPlanner)
      planner_stalled_until_ = fault.time_s + fault.duration_s;
  }
}

}  // namespace mrtsltp::sim
