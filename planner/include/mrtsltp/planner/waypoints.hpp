// The positions to plan, as a whole, with what gives each segment its feed V_F: the planner's
// input before it is streamed (buffer 1 of the paper's Fig. 28), as a position CSV, a scenario or
// the robot's rough interpolation of a task-space path gives it.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace mrtsltp::planner {

struct Waypoints {
  std::vector<Eigen::VectorXd> positions;  // q_0, q_1, ...; all of one size (the axes)
  // Optional, one per position, strictly increasing, s: the feed of segment i is the paper's
  // "distance divided by the sampling period", L_i / (t_{i+1} - t_i). Empty: none.
  std::vector<double> times;
  // Optional, not with times: the feed V_F of the segment that starts at each position (the last
  // one starts none). Empty: none.
  std::vector<double> feeds;
};

// The feed velocity V_F of the segment that ends at positions[i] (i >= 1): from the times, from
// the feeds, or unlimited (infinity) with neither. A repeated point (a segment of zero length,
// which the planner merges) has no feed: infinity.
double feed_of_segment_ending_at(const Waypoints& waypoints, std::size_t i);

// The feed L / (t_to - t_from) of a segment of length `length` (>= 0) between times t_from <
// t_to; infinity for a repeated point (length 0). Never 0 or NaN for finite times: a difference
// of times that overflows (t_from = -1e308, t_to = 1e308) is taken at half scale, and a feed that
// underflows to 0 is the smallest positive double, which the planner then refuses as below the
// speeds it can represent rather than as "not > 0".
double feed_from_times(double length, double t_from, double t_to);

}  // namespace mrtsltp::planner
