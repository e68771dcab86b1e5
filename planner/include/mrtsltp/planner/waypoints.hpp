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

}  // namespace mrtsltp::planner
