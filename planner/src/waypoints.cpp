#include "mrtsltp/planner/waypoints.hpp"

#include <cmath>
#include <limits>

namespace mrtsltp::planner {

double feed_of_segment_ending_at(const Waypoints& waypoints, std::size_t i) {
  if (!waypoints.times.empty()) {
    const double length = (waypoints.positions[i] - waypoints.positions[i - 1]).norm();
    return feed_from_times(length, waypoints.times[i - 1], waypoints.times[i]);
  }
  if (!waypoints.feeds.empty()) return waypoints.feeds[i - 1];
  return std::numeric_limits<double>::infinity();
}

double feed_from_times(double length, double t_from, double t_to) {
  if (length == 0) return std::numeric_limits<double>::infinity();  // repeated point, merged
  const double duration = t_to - t_from;
  // Halving is exact for times this large, and the half-scale difference cannot overflow.
  const double feed =
      std::isinf(duration) ? (0.5 * length) / (0.5 * t_to - 0.5 * t_from) : length / duration;
  return feed > 0 ? feed : std::numeric_limits<double>::denorm_min();
}

}  // namespace mrtsltp::planner
