#include "segment_window.hpp"

#include <algorithm>
#include <limits>

namespace mrtsltp::planner {

SegmentWindow::SegmentWindow(const AxisLimits& limits, const PlannerOptions& options,
                             const Eigen::Ref<const Eigen::VectorXd>& start)
    : limits_(limits),
      adaptive_(options.lookahead == kAdaptiveLookahead),
      lookahead_(options.lookahead),
      corner_tolerance_(options.corner_tolerance),
      blend_(options.blend),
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
  if (blend_ == Blend::Geometric) blend_reaches_.resize(slots_.size());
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
    if (blend_ == Blend::Geometric) {
      blend_reaches_[ring_index(count_ - 1)] =
          GeometricBlend(before.geometry, before.end_corner, limits_).reach();
    }
  }
  last_point_ = position;
  ++count_;
  peak_count_ = std::max(peak_count_, count_);
  ++segments_appended_;
  if (since_pass_ == SincePass::Short) since_pass_ = SincePass::ShortThenGrown;
  return true;
}

void SegmentWindow::drop_front() {
  front_ = static_cast<int>(ring_index(1));
  --count_;
  ++segments_completed_;
}

double SegmentWindow::corner_speed_sq_cap(int j, const SpeedCaps& caps) const {
  const Slot& s = slot(j);
  const Slot& next = slot(j + 1);
  // 2.3: the transition speed is capped by both segments.
  const double cap = std::min(caps.of(s.feed, s.geometry.max_velocity),
                              caps.of(next.feed, next.geometry.max_velocity));
  return cap * cap;
}

KnotCaps SegmentWindow::knot_caps(int j, const SpeedCaps& caps) const {
  const double feed = std::min(caps.of_feed(slot(j).feed), caps.of_feed(slot(j + 1).feed));
  const double scale = caps.velocity_scale();
  return {feed * feed, scale * scale};
}

WindowSegment SegmentWindow::window_segment(int j, int k, const SpeedCaps& caps) const {
  const Slot& s = slot(j);
  WindowSegment w;
  w.length = s.geometry.length;
  w.accel = s.geometry.max_acceleration;
  if (j + 1 < k) {
    w.end_radius_per_speed_sq = s.end_corner.radius_per_speed_sq;
    w.end_speed_sq_cap =
        std::min(s.end_corner.geometric_speed_sq_cap, corner_speed_sq_cap(j, caps));
  }
  return w;  // the window's last segment ends at rest: c = 0, cap 0
}

double SegmentWindow::rest_leg(int j) const {
  if (blend_ != Blend::Geometric || (!adaptive_ && lookahead_ == 1)) return 0;
  if (j + 1 < count_) return slot(j).end_corner.leg;
  return finished_ ? 0.0 : slot(j).geometry.length / 2;
}

double SegmentWindow::straight_length(int j, int k) const {
  const double start_leg = j > 0 ? slot(j - 1).end_corner.leg : 0.0;
  const double end_leg = j + 1 < k ? slot(j).end_corner.leg : rest_leg(j);
  // Each leg is at most half of the segment (describe_corner); max() only guards the rounding.
  return std::max(slot(j).geometry.length - start_leg - end_leg, 0.0);
}

double SegmentWindow::blend_exit_bound(int j, int k, double next_bound) const {
  return next_bound + 2 * slot(j + 1).geometry.max_acceleration * straight_length(j + 1, k);
}

double SegmentWindow::bound_before(int j, int k, const SpeedCaps& caps, const WindowSegment& before,
                                   const WindowSegment& after, double bound) const {
  if (blend_ == Blend::Paper) {
    return reverse_bound(after, before.end_radius_per_speed_sq, before.end_speed_sq_cap, bound);
  }
  return blend_entry_bound(j - 1, knot_caps(j - 1, caps), blend_exit_bound(j - 1, k, bound));
}

double SegmentWindow::ceiling(int j, const SpeedCaps& caps, const WindowSegment& segment) const {
  if (blend_ == Blend::Paper) return segment.end_speed_sq_cap;
  return blend_entry_bound(j, knot_caps(j, caps), std::numeric_limits<double>::infinity());
}

double SegmentWindow::reverse_pass(int k, const SpeedCaps& caps) {
  const double bound = propagate(k, caps);
  // Adaptive, the plan is final once the front segment's end corner is (for the paper's blend; the
  // geometric blend's knots also depend on the bound of the corner after it).
  const std::int64_t needed = segments_completed_ + (blend_ == Blend::Geometric ? 1 : 0);
  const bool short_window = adaptive_ ? final_corner_ < needed : k < lookahead_;
  since_pass_ = short_window && !finished_ ? SincePass::Short : SincePass::Full;
  return bound;
}

void SegmentWindow::update_bounds_after_append(const SpeedCaps& caps) {
  if (++appends_since_pass_ <= count_ / 8) return;
  propagate(count_, caps);
}

// The reverse pass of lookahead.hpp, from the window's end towards the front. U at corner a
// depends only on segment a + 1, corner a and U at corner a + 1; since the previous window, only
// the corner after its last segment (absolute index previous_window_end_) has changed. So once a
// bound at a corner a <= previous_window_end_ - 1 equals the one stored there, every bound before
// it is unchanged too, and the pass stops (grbl's planner makes the same observation): a re-plan
// per segment then costs a few steps instead of k, with bit-identical results.
double SegmentWindow::propagate(int k, const SpeedCaps& caps) {
  appends_since_pass_ = 0;
  const std::int64_t previous_end = previous_window_end_;
  previous_window_end_ = segments_completed_ + k - 1;
  bool seek_final = adaptive_;  // the first final corner met from the end is the last one
  double bound = 0;             // at rest at the window's end
  // The scalars of the paper's steps; the geometric blend's steps read the slots instead.
  auto paper_segment = [&](int j) {
    return blend_ == Blend::Paper ? window_segment(j, k, caps) : WindowSegment{};
  };
  WindowSegment after = paper_segment(k - 1);
  for (int j = k - 1; j >= 1; --j) {
    const WindowSegment before = paper_segment(j - 1);
    bound = bound_before(j, k, caps, before, after, bound);
    const std::int64_t corner = segments_completed_ + j - 1;
    if (seek_final && corner <= final_corner_) seek_final = false;  // known already
    if (seek_final && (bound == ceiling(j - 1, caps, before) ||
                       (j + 1 < k && bound == bound_before(j, k, caps, before, after,
                                                           ceiling(j, caps, after))))) {
      final_corner_ = corner;  // see update_bounds_after_append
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
