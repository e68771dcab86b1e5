// A reference for the planner's durations: the time-optimal traversal, under the per-axis velocity
// and acceleration limits alone, of the exact geometric path a trajectory follows.
//
// The path (BlendedPath) is the polyline's straight parts and, at each corner, the quadratic
// transition curve the planner traces (transition.hpp): control points q_c - leg_in R_i, q_c,
// q_c + leg_out R_{i+1}, the same corner deviation as the planner's; legs of 0 make a sharp
// corner, passed at rest. plan_and_trace() runs the planner and rebuilds that path from the
// transitions it reports (RealtimePlanner::set_transition_observer); distance_from_path() checks
// that every sample lies on it.
//
// time_optimal_duration() is the phase-plane method on that path in arc length s, with the exact
// first and second derivatives q'(s), q''(s) of each piece (no finite differences): the state is
// x = s-dot^2, the control u = s-ddot, x_{i+1} = x_i + 2 u_i (s_{i+1} - s_i); at every grid
// point |q'_j| sqrt(x) <= V_max^j and |q'_j u + q''_j x| <= A_max^j. A backward pass finds the
// largest x_i from which the end can still be reached at rest (the controllable set [0, X_i], by
// bisection), then the greedy forward pass from rest takes the largest u that stays within it;
// the time is sum 2 ds / (sqrt(x_i) + sqrt(x_{i+1})). The constraint is imposed at the start of
// each interval (a first-order scheme): the result converges as the grid step shrinks, and the
// tests check that halving the step changes it by < 0.1 % (time_optimality_test.cpp).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mrtsltp/planner/realtime.hpp"

namespace mrtsltp::planner::testing {

struct BlendedPath {
  std::vector<Eigen::VectorXd> points;  // the polyline, repeated points merged
  // Per corner c = 1 .. points.size() - 2 (index c - 1): the transition's legs along the
  // incoming and the outgoing segment.
  std::vector<double> leg_in, leg_out;
};

// Minimum time from rest to rest along `path`, on a grid of about `grid_step` in arc length
// (every piece gets at least 16 intervals).
double time_optimal_duration(const BlendedPath& path, const Eigen::VectorXd& max_velocity,
                             const Eigen::VectorXd& max_acceleration, double grid_step);

// The largest distance of the path from a corner point: the corner deviation of the transitions.
double max_corner_deviation(const BlendedPath& path);

// The path with every transition as wide as a corner deviation of `deviation` allows (symmetric
// legs L = 4 deviation / ||R_{i+1} - R_i||, the deviation of a symmetric quadratic transition
// being L ||dR|| / 4), at most half of each segment, as the planner's own bound: the geometry a
// time-optimal path follower (e.g. Kunz & Stilman's, with circular blends) gives every corner at
// that maximum deviation, whatever the speed there.
BlendedPath widened(const BlendedPath& path, double deviation);

// The largest distance from a sample to the path, following the samples in order.
double distance_from_path(const BlendedPath& path, const std::vector<Eigen::VectorXd>& samples);

struct TracedRun {
  std::vector<Eigen::VectorXd> samples;
  BlendedPath path;     // the path the samples follow
  double duration = 0;  // until the first sample at the final position
};

// Runs the planner over `points` (all available at once, no commands) and rebuilds its path.
TracedRun plan_and_trace(const AxisLimits& limits, const PlannerOptions& options,
                         const std::vector<Eigen::VectorXd>& points);

}  // namespace mrtsltp::planner::testing
