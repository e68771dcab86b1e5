#include "block.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "transition.hpp"

namespace mrtsltp::planner {

double Block::transition_peak_speed() const {
  if (!geometric()) return corner_speed;
  return std::sqrt(*std::max_element(std::begin(knots.y), std::end(knots.y)));
}

double Block::exit_speed() const {
  return geometric() ? std::sqrt(knots.y[kBlendPieces]) : corner_speed;
}

double Block::position(const SegmentWindow::Slot& front, const Eigen::VectorXd& corner_point,
                       const AxisLimits& limits, double local,
                       Eigen::Ref<Eigen::VectorXd> out) const {
  if (on_straight()) {
    const double s = start_offset + straight.distance_at(local);
    out = front.start + front.geometry.direction * s;
    return straight.speed_at(local);
  }
  const bool scaling = state == BlockState::ScaledTransition;
  const double tau =
      scaling ? scaled.tau() : std::min(local - straight.duration(), transition_time);
  const double scale = scaling ? scaled.sigma() : 1.0;
  if (geometric()) {
    const GeometricBlend blend(front.geometry, front.end_corner, limits);
    const GeometricBlend::State state = blend.state_at(knots, tau);
    blend.position(corner_point, state, out);
    return blend.path_speed(state) * scale;
  }
  transition_position(corner_point, front.geometry, front.end_corner, corner_speed, tau, out);
  return corner_speed * scale;
}

}  // namespace mrtsltp::planner
