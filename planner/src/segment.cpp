#include "segment.hpp"

#include <cmath>
#include <limits>

namespace mrtsltp::planner {

double largest_scale_within(const Eigen::Ref<const Eigen::VectorXd>& unit_vector,
                            const Eigen::VectorXd& per_axis_bound) {
  double scale = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < unit_vector.size(); ++j) {
    const double component = std::abs(unit_vector[j]);
    if (component > 0) scale = std::min(scale, per_axis_bound[j] / component);
  }
  return scale;
}

void describe_segment(const Eigen::Ref<const Eigen::VectorXd>& from,
                      const Eigen::Ref<const Eigen::VectorXd>& to, const AxisLimits& limits,
                      Segment& out) {
  out.direction = to - from;
  out.length = out.direction.norm();
  out.direction /= out.length;  // eq. 1
  out.max_velocity = largest_scale_within(out.direction, limits.max_velocity);
  out.max_acceleration = largest_scale_within(out.direction, limits.max_acceleration);
}

}  // namespace mrtsltp::planner
