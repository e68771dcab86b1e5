// The caps the operator's commands put on every segment's speed: the feed override F (section
// 3.1) and the stop command (3.2).
#pragma once

#include <algorithm>

namespace mrtsltp::planner {

struct SpeedCaps {
  double feed_override = 1;  // F
  bool stop = false;         // a stop is requested: every cap is 0

  // The cap of a segment with feed V_F and generalized maximum velocity V_max,i (eq. 3): V_F
  // scaled by the override, capped by V_max,i; an override below 1 also scales V_max,i so that it
  // slows segments whose feed is unlimited.
  double of(double feed, double max_velocity) const {
    if (stop) return 0;
    return std::min(feed_override * feed, std::min(1.0, feed_override) * max_velocity);
  }
  // The two parts of that cap apart: the feed's, and the factor on V_max (whose per-axis form the
  // geometric blend applies along its curve).
  double of_feed(double feed) const { return stop ? 0 : feed_override * feed; }
  double velocity_scale() const { return stop ? 0 : std::min(1.0, feed_override); }
};

}  // namespace mrtsltp::planner
