#include "segment_window.hpp"

#include <algorithm>

namespace mrtsltp::planner {

SegmentWindow::SegmentWindow(const AxisLimits& limits, const PlannerOptions& options,
                             const Eigen::Ref<const Eigen::VectorXd>& start)
    : limits_(limits),
      adaptive_(options.lookahead == kAdaptiveLookahead),
      lookahead_(options.lookahead),
      corner_tolerance_(options.corner_tolerance),
      incremental_reverse_pass_(options.incremental_reverse_pass),
      last_point_(start),
      final_position_(start) {
  const int n = limits_.axes();
  slots_.resize(adaptive_ ? static_cast<std::size_t>(options.max_lookahead)
                          : static_cast<std::size_t>(options.lookahead) + 1);
  for (Slot& s : slots_) {
    s.start.resize(n);
    s.geometry.direction.resize(n);
    s.end_corner.accel_direction.resize(n);
  }
}

bool SegmentWindow::append(const Eigen::Ref<const Eigen::VectorXd>& position, double feed) {
  final_position_ = position;  // the stream ends exactly here, merged or not
  if (is_repeated_point(position, last_point_)) return false;  // merged

  Slot& added = mutable_slot(count_);
  added.start = last_point_;
  describe_segment(last_point_, position, limits_, added.geometry);
  added.feed = feed;
  if (count_ > 0) {
    Slot& before = mutable_slot(count_ - 1);
    describe_corner(before.geometry, added.geometry, limits_, corner_tolerance_, before.end_corner);
  }
  last_point_ = position;
  ++count_;
  peak_count_ = std::max(peak_count_, count_);
  ++segments_appended_;
  if (since_pass_ == SincePass::Short) since_pass_ = SincePass::ShortThenGrown;
  return true;
}

void SegmentWindow::drop_front() {
  front_ = (front_ + 1) % capacity();
  --count_;
  ++segments_completed_;
}

WindowSegment SegmentWindow::window_segment(int j, int k, const SpeedCaps& caps) const {
  const Slot& s = slot(j);
  WindowSegment w;
  w.length = s.geometry.length;
  w.accel = s.geometry.max_acceleration;
  if (j + 1 < k) {
    const Slot& next = slot(j + 1);
    // 2.3: the transition speed is capped by both segments.
    const double cap = std::min(caps.of(s.feed, s.geometry.max_velocity),
                                caps.of(next.feed, next.geometry.max_velocity));
    w.end_radius_per_speed_sq = s.end_corner.radius_per_speed_sq;
    w.end_speed_sq_cap = std::min(s.end_corner.geometric_speed_sq_cap, cap * cap);
  }
  return w;  // the window's last segment ends at rest: c = 0, cap 0
}

double SegmentWindow::reverse_pass(int k, const SpeedCaps& caps) {
  const double bound = propagate(k, caps);
  const bool short_window = adaptive_ ? final_corner_ < segments_completed_ : k < lookahead_;
  since_pass_ = short_window && !finished_ ? SincePass::Short : SincePass::Full;
  return bound;
}

void SegmentWindow::update_bounds(const SpeedCaps& caps) { propagate(count_, caps); }

// The reverse pass of lookahead.hpp, from the window's end towards the front. U at corner a
// depends only on segment a + 1, corner a and U at corner a + 1; since the previous window, only
// the corner after its last segment (absolute index previous_window_end_) has changed. So once a
// bound at a corner a <= previous_window_end_ - 1 equals the one stored there, every bound before
// it is unchanged too, and the pass stops (grbl's planner makes the same observation): a re-plan
// per segment then costs a few steps instead of k, with bit-identical results.
double SegmentWindow::propagate(int k, const SpeedCaps& caps) {
  const std::int64_t previous_end = previous_window_end_;
  previous_window_end_ = segments_completed_ + k - 1;
  bool seek_final = adaptive_;  // the first final corner met from the end is the last one
  double bound = 0;             // at rest at the window's end
  WindowSegment after = window_segment(k - 1, k, caps);
  for (int j = k - 1; j >= 1; --j) {
    const WindowSegment before = window_segment(j - 1, k, caps);
    bound = reverse_bound(after, before.end_radius_per_speed_sq, before.end_speed_sq_cap, bound);
    const std::int64_t corner = segments_completed_ + j - 1;
    if (seek_final && corner <= final_corner_) seek_final = false;  // known already
    if (seek_final &&
        (bound == before.end_speed_sq_cap ||
         (j + 1 < k && bound == reverse_bound(after, before.end_radius_per_speed_sq,
                                              before.end_speed_sq_cap, after.end_speed_sq_cap)))) {
      final_corner_ = corner;  // see update_bounds
      seek_final = false;
    }
    Slot& corner_slot = mutable_slot(j - 1);
    if (incremental_reverse_pass_ && corner <= previous_end - 1 && bound == corner_slot.end_bound) {
      return slot(0).end_bound;
    }
    corner_slot.end_bound = bound;
    after = before;
  }
  return bound;
}

}  // namespace mrtsltp::planner
