// Buffer 2 of the paper's Fig. 28: the segments known ahead of the robot, each with its geometry
// (eq. 1-3) and the corner at its end (2.2-2.3) computed once, when its position arrives.
//
// With a fixed k (PlannerOptions::lookahead) the look-ahead window is k segments: the front
// segment, being executed, and the k - 1 after it; MSLTP plans over them, ending at rest at the
// window's end. The ring holds k + 1: the window and the segment that enters it when the front
// segment is done, so that the next window is complete as soon as a block ends, inside
// next_sample(), before the caller can append again.
//
// Adaptive (kAdaptiveLookahead), the window is the whole ring, allocated to max_lookahead, and it
// is full as soon as the bounds of the front segment's end corner and of the one after it are
// final: the same whatever segments follow (see update_bounds_after_append). Memory is bounded by
// the ring, not by the stream.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometric_blend.hpp"
#include "lookahead.hpp"
#include "mrtsltp/planner/limits.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "segment.hpp"
#include "speed_caps.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {

class SegmentWindow {
 public:
  struct Slot {
    Eigen::VectorXd start;  // position at the segment's start
    Segment geometry;
    double feed = 0;       // V_F
    Corner end_corner;     // the corner with the next segment (valid if there is one)
    double end_bound = 0;  // U at end_corner from the last reverse pass that reached it
  };

  // Allocates the ring; `options` must be valid.
  SegmentWindow(const AxisLimits& limits, const PlannerOptions& options,
                const Eigen::Ref<const Eigen::VectorXd>& start);

  int count() const { return count_; }  // segments in the ring
  bool adaptive() const { return adaptive_; }
  // No more segments needed now: the ring is full, or (adaptive) the next two blocks' bounds are
  // final; for the geometric blend the next three, since a block's blend also needs the bound of
  // the corner after it, and a segment that its two blends cover entirely has no straight part
  // left in which to re-plan once more positions arrive.
  bool full() const {
    const int blocks = blend_ == Blend::Geometric ? 2 : 1;
    return count_ == capacity() || (adaptive_ && final_corner_ >= segments_completed_ + blocks);
  }
  // k, the segments MSLTP plans over: the fixed k (or fewer while the ring holds fewer), or all.
  int window_size() const { return adaptive_ ? count_ : std::min(count_, lookahead_); }
  bool finished() const { return finished_; }
  // Segment i from the front (0: the one being executed), i < count().
  const Slot& slot(int i) const { return slots_[ring_index(i)]; }
  // Where segment i ends.
  const Eigen::VectorXd& end_point(int i) const {
    return i + 1 < count_ ? slot(i + 1).start : last_point_;
  }
  // The end of the last segment appended (the start before any).
  const Eigen::VectorXd& last_point() const { return last_point_; }
  // The last position appended, kept even when it was merged into the one before.
  const Eigen::VectorXd& final_position() const { return final_position_; }
  std::int64_t segments_appended() const { return segments_appended_; }
  std::int64_t segments_completed() const { return segments_completed_; }
  int peak_count() const { return peak_count_; }  // the most segments held at once

  // Appends the segment to `position` (checked by the planner; not full, not finished) and returns
  // true, or merges a repeated point and returns false.
  bool append(const Eigen::Ref<const Eigen::VectorXd>& position, double feed);
  void finish() { finished_ = true; }
  // The front segment is done.
  void drop_front();

  // The scalars MSLTP needs of segment j of a window of k segments under the caps (for the paper's
  // blend; the geometric blend's straight parts are what its fixed legs leave, straight_length).
  WindowSegment window_segment(int j, int k, const SpeedCaps& caps) const;
  // The geometric blend's caps at segment j's end corner under the caps (both segments' feeds).
  KnotCaps knot_caps(int j, const SpeedCaps& caps) const;
  // Geometric blend: the reverse step through the blend at segment j's end corner.
  const BlendReach& blend_reach(int j) const { return blend_reaches_[ring_index(j)]; }
  // Geometric blend: the length of segment j's straight part in a window of k segments, between
  // the legs of its two corners (the first segment's start corner included: the block's offset).
  double straight_length(int j, int k) const;
  // Geometric blend: how far before its end the window's last segment j comes to rest. Not at its
  // end point as for the paper's blend: a later window blends that corner with a leg fixed by the
  // geometry, and its path does not pass the corner point, so resting there would not be a plan
  // of the later window (the sliding window's safety, lookahead.hpp, needs it to be). Resting
  // where that blend begins is: at the leg when the next segment is known, at half the segment
  // (the longest a leg can be) when not. 0 at the stream's end, and with a fixed k = 1, whose
  // windows never hold a corner: every corner is then passed at rest, as for the paper's blend.
  double rest_leg(int j) const;
  // Geometric blend: the bound on the speed^2 where the blend at segment j's end corner ends, from
  // the bound at the end corner of segment j + 1 (`next_bound`; 0 when that one ends the window):
  // the straight part between them can brake at A_max from there.
  double blend_exit_bound(int j, int k, double next_bound) const;
  // Reverse pass (2.4) over the window of the first k segments; returns U at the front segment's
  // end corner. Remembers the window, for the next pass and for grew_since_short_plan().
  double reverse_pass(int k, const SpeedCaps& caps);
  // The adaptive window after an append: the reverse pass over the whole ring, which also finds
  // the last corner whose bound is final, once in every count() / 8 + 1 appends. While the window
  // grows, each new segment changes the bound of every corner within braking distance of its end,
  // so a pass per append would cost a step per corner per append: O(count * m) for m appends in a
  // period, tens of ms for the geometric blend's long windows on a dense curve. In batches the
  // period costs O(count log m), and the window takes up to an eighth more segments than its
  // front depends on; final bounds do not change with more segments, so the plan is the same. A
  // block planned meanwhile runs its own pass (reverse_pass), which leaves the bounds current. More
  // segments only raise bounds (lookahead.hpp: U is monotone in the bound at the window's end), so
  // a bound U_a is final when it equals its cap W_a, or when it is the same for every bound the
  // corner after it can still take: U_a = f(U_{a+1}) with f monotone and U_{a+1} <= W_{a+1}, so
  // f(U_{a+1}) == f(W_{a+1}) proves it (the window's last segment has no end corner yet: only the
  // first test applies before it). Every bound before a final one is final too; a finished stream
  // is final throughout.
  void update_bounds_after_append(const SpeedCaps& caps);
  // Every cap may have changed (a command): the next reverse pass runs in full, and no bound is
  // known to be final.
  void forget_previous_window() {
    previous_window_end_ = -1;
    final_corner_ = -1;
  }
  // True when the last pass had fewer than k segments before the end of an unfinished stream and
  // more have arrived since: the block being executed could now be planned better.
  bool grew_since_short_plan() const { return since_pass_ == SincePass::ShortThenGrown; }

 private:
  enum class SincePass { Full, Short, ShortThenGrown };

  int capacity() const { return static_cast<int>(slots_.size()); }
  // The cap on the speed^2 at segment j's end corner under the caps (2.3: both segments' caps).
  double corner_speed_sq_cap(int j, const SpeedCaps& caps) const;
  // Where segment i from the front is in the ring (i <= count() <= capacity()): front_ + i wraps
  // at most once, and a subtraction is several times cheaper than the division of %, which the
  // reverse pass would pay at every corner it visits.
  std::size_t ring_index(int i) const {
    const int index = front_ + i;
    return static_cast<std::size_t>(index < capacity() ? index : index - capacity());
  }
  // The reverse step of 2.4: the bound at the end corner of segment j - 1 from `bound` at the end
  // corner of segment j, for either blend (before, after: window_segment of j - 1 and j, which
  // the paper's step reads), and the largest bound the end corner of segment j can have whatever
  // follows (`segment`'s cap for the paper's blend).
  double bound_before(int j, int k, const SpeedCaps& caps, const WindowSegment& before,
                      const WindowSegment& after, double bound) const;
  double ceiling(int j, const SpeedCaps& caps, const WindowSegment& segment) const;
  // The geometric blend's entry bound at segment j's end corner from its exit bound.
  double blend_entry_bound(int j, const KnotCaps& caps, double exit_bound) const {
    return blend_reach(j).entry_bound(caps, exit_bound);
  }
  // The reverse pass over the first k segments, without changing since_pass_ (see reverse_pass).
  double propagate(int k, const SpeedCaps& caps);
  Slot& mutable_slot(int i) { return slots_[ring_index(i)]; }

  AxisLimits limits_;
  bool adaptive_;
  int lookahead_;
  double corner_tolerance_;
  Blend blend_;
  bool incremental_reverse_pass_;
  std::vector<Slot> slots_;  // the ring, k + 1 slots
  // The geometric blend's reverse step at each slot's end corner, beside the ring (456 bytes per
  // slot, which the paper's blend does not need).
  std::vector<BlendReach> blend_reaches_;
  int front_ = 0;
  int count_ = 0;
  Eigen::VectorXd last_point_;
  Eigen::VectorXd final_position_;
  bool finished_ = false;
  std::int64_t segments_appended_ = 0;
  std::int64_t segments_completed_ = 0;
  int peak_count_ = 0;
  // Absolute index of the last segment of the previous window (-1: none). The reverse pass of the
  // next window stops where it reproduces a bound of the previous one (see reverse_pass).
  std::int64_t previous_window_end_ = -1;
  // Absolute index of the last corner (the end corner of that segment) whose bound is final under
  // the current caps (-1: none known); adaptive windows only.
  std::int64_t final_corner_ = -1;
  SincePass since_pass_ = SincePass::Full;
  int appends_since_pass_ = 0;  // see update_bounds_after_append
};

}  // namespace mrtsltp::planner
