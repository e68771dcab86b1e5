#include "block.hpp"

#include <algorithm>

#include "transition.hpp"

namespace mrtsltp::planner {

double Block::position(const SegmentWindow::Slot& front, const Eigen::VectorXd& corner_point,
                       double local, Eigen::Ref<Eigen::VectorXd> out) const {
  if (on_straight()) {
    const double s = start_offset + straight.distance_at(local);
    out = front.start + front.geometry.direction * s;
    return straight.speed_at(local);
  }
  const bool scaling = state == BlockState::ScaledTransition;
  const double tau =
      scaling ? scaled.tau() : std::min(local - straight.duration(), transition_time);
  transition_position(corner_point, front.geometry, front.end_corner, corner_speed, tau, out);
  return corner_speed * (scaling ? scaled.sigma() : 1.0);
}

}  // namespace mrtsltp::planner
