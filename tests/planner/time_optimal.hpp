// A reference for the planner's durations: the time-optimal traversal (per-axis velocity and
// acceleration limits) of a given geometric path, by the phase-plane method on a fine arc-length
// grid (the TOPP-RA formulation: reachable sets of s-dot^2 backwards, then the greedy forward
// pass). Applied to the path a trajectory actually followed, it tells how far the trajectory's
// timing is from the fastest possible on the same path, same corner deviations included.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mrtsltp::planner::testing {

// `path`: points of the geometric path in order (e.g. the samples of a trajectory; repeated
// points are ignored). Returns the minimum time from rest to rest along it.
double time_optimal_duration(const std::vector<Eigen::VectorXd>& path,
                             const Eigen::VectorXd& max_velocity,
                             const Eigen::VectorXd& max_acceleration, double grid_step);

}  // namespace mrtsltp::planner::testing
