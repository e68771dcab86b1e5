#include "mrtsltp/planner/waypoints.hpp"

#include <limits>

namespace mrtsltp::planner {

double feed_of_segment_ending_at(const Waypoints& waypoints, std::size_t i) {
  if (!waypoints.times.empty()) {
    const double length = (waypoints.positions[i] - waypoints.positions[i - 1]).norm();
    if (length == 0) return std::numeric_limits<double>::infinity();  // repeated point, merged
    return length / (waypoints.times[i] - waypoints.times[i - 1]);
  }
  if (!waypoints.feeds.empty()) return waypoints.feeds[i - 1];
  return std::numeric_limits<double>::infinity();
}

}  // namespace mrtsltp::planner
