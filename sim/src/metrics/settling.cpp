#include "mrtsltp/sim/metrics/settling.hpp"

#include <algorithm>

namespace mrtsltp::sim {

Settling settling(const std::vector<double>& t, const std::vector<robot::Vector6d>& demand,
                  const std::vector<Eigen::Vector3d>& tool_mm) {
  Settling s;
  const std::size_t n = t.size();
  std::size_t rest = n - 1;
  while (rest > 0 && demand[rest - 1] == demand[n - 1]) --rest;
  std::size_t settled = n - 1;
  while (settled > rest && (tool_mm[settled - 1] - tool_mm[n - 1]).norm() <= kSettleBandMm)
    --settled;
  s.rest_row = rest;
  s.settled_row = settled;
  s.settling_time_s = t[settled] - t[rest];
  // Peak to peak in space: the diameter of the tool's positions while it settles.
  for (std::size_t i = rest; i <= settled; ++i) {
    for (std::size_t j = i + 1; j <= settled; ++j)
      s.residual_vibration_mm = std::max(s.residual_vibration_mm, (tool_mm[i] - tool_mm[j]).norm());
  }
  return s;
}

}  // namespace mrtsltp::sim
