#include "mrtsltp/planner/position_source.hpp"

namespace mrtsltp::planner {

void fill_window(RealtimePlanner& planner, PositionSource& source) {
  while (true) {
    if (source.exhausted()) {
      planner.finish();
      return;
    }
    if (!planner.can_append()) return;
    double feed = 0;
    const Eigen::VectorXd* position = source.next(feed);
    if (position == nullptr) return;
    planner.append(*position, feed);
  }
}

const Eigen::VectorXd* WaypointSource::next(double& feed) {
  if (exhausted()) return nullptr;
  feed = feed_of_segment_ending_at(waypoints_, next_);
  return &waypoints_.positions[next_++];
}

}  // namespace mrtsltp::planner
