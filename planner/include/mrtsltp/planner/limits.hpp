// Per-axis kinematic limits of the paper's problem statement (section 2.1): V_max^j and A_max^j.
#pragma once

#include <Eigen/Core>

namespace mrtsltp::planner {

struct AxisLimits {
  Eigen::VectorXd max_velocity;      // V_max^j, joint units per second (rad/s), > 0
  Eigen::VectorXd max_acceleration;  // A_max^j, joint units per second^2 (rad/s^2), > 0

  int axes() const { return static_cast<int>(max_velocity.size()); }
};

// The largest number of axes the planner accepts (docs/cli.md: N from 1 to 32).
constexpr int kMaxAxes = 32;

// The lowest speed (a V_max^j or a feed V_F) the planner can represent, 1.49e-151: it plans
// squared speeds, and the lowest cap a segment can get is its speed at the lowest feed override
// (RealtimePlanner::kMinFeedOverride, 1e-3), whose square must be a normal double. Below, the
// square underflows (to 0 below about 1e-159) and the motion would be planned as none at all.
bool speed_is_representable(double v);
extern const double kMinRepresentableSpeed;

// Throws std::invalid_argument naming the axis and the value when the limits are not usable:
// sizes differ, no axis or more than kMaxAxes, a value that is not finite or not > 0, a velocity
// that is not speed_is_representable.
void validate(const AxisLimits& limits);

}  // namespace mrtsltp::planner
