// An independent checker of sampled trajectories for the planner's tests: it knows only the input
// polyline, the limits and the samples, never the planner's internals, and checks the invariants
// of docs/architecture.md by finite differences.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mrtsltp::planner::testing {

struct CheckInput {
  std::vector<Eigen::VectorXd> polyline;  // distinct consecutive points (repeats removed)
  Eigen::VectorXd max_velocity, max_acceleration;
  double period = 0.001;
  double corner_tolerance = 1e300;  // as given to the planner
  // Extra allowance on the corner deviation (the S-filter's bound, for filtered trajectories).
  double extra_deviation = 0;
  // The run ended with a stop command: at rest on the path, not at the last position.
  bool ends_stopped = false;
};

struct CheckResult {
  double max_velocity_ratio = 0;           // max_j,k |v_j| / V_max^j
  double max_acceleration_ratio = 0;       // max_j,k |a_j| / A_max^j
  double worst_deviation_excess = -1e300;  // max over samples of (distance - allowed)
  std::vector<std::string> failures;       // empty when every invariant holds
};

// Removes points that repeat the previous one (as the planner merges them).
std::vector<Eigen::VectorXd> distinct_points(const std::vector<Eigen::VectorXd>& points);

CheckResult check_trajectory(const CheckInput& input, const std::vector<Eigen::VectorXd>& samples);

}  // namespace mrtsltp::planner::testing
