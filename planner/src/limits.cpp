#include "mrtsltp/planner/limits.hpp"

#include <cfloat>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mrtsltp/planner/realtime.hpp"

namespace mrtsltp::planner {

bool speed_is_representable(double v) {
  const double lowest = RealtimePlanner::kMinFeedOverride * v;
  return lowest * lowest >= DBL_MIN;
}

const double kMinRepresentableSpeed = std::sqrt(DBL_MIN) / RealtimePlanner::kMinFeedOverride;

namespace {
void validate_values(const Eigen::VectorXd& values, const char* what) {
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    const double v = values[j];
    if (!std::isfinite(v) || !(v > 0)) {
      throw std::invalid_argument(std::string(what) + " of axis " + std::to_string(j + 1) +
                                  " must be a finite number > 0, got " + std::to_string(v));
    }
  }
}
}  // namespace

void validate(const AxisLimits& limits) {
  const auto n = limits.max_velocity.size();
  if (n < 1 || n > kMaxAxes) {
    throw std::invalid_argument("the number of axes must be between 1 and " +
                                std::to_string(kMaxAxes) + ", got " + std::to_string(n));
  }
  if (limits.max_acceleration.size() != n) {
    throw std::invalid_argument("max velocity has " + std::to_string(n) +
                                " axes but max acceleration has " +
                                std::to_string(limits.max_acceleration.size()));
  }
  validate_values(limits.max_velocity, "max velocity");
  validate_values(limits.max_acceleration, "max acceleration");
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!speed_is_representable(limits.max_velocity[j])) {
      char text[64];
      std::snprintf(text, sizeof text, "%.17g", limits.max_velocity[j]);
      throw std::invalid_argument("max velocity of axis " + std::to_string(j + 1) + " is " + text +
                                  ", below the lowest speed the planner can represent, 1.5e-151");
    }
  }
}

}  // namespace mrtsltp::planner
