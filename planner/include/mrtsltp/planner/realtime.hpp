// MRTSLTP, the paper's Algorithm 2 (section 4.2): the streaming planner.
//
// Positions arrive one by one (buffer 1 -> buffer 2 of the paper's Fig. 28) and are kept in a
// window of at most k segments ahead of the one being executed, so memory is bounded by k, not by
// the stream. Each time the robot finishes a block (the straight part of the front segment and the
// transition at its end), the front segment is dropped and MSLTP (lookahead.hpp) re-plans the
// window from the committed transition speed; only its first block is executed. The window ends at
// rest at the last known position, so the plan is always safe to execute with what is known; when
// the window had room and more positions arrive, the straight part being executed is re-planned
// from the current position and speed (the transition being executed is never changed).
//
// Real-time commands (section 3), accepted between any two samples:
//   - feed override F (3.1): every segment's cap becomes min(F V_F, min(1, F) V_max); an increase
//     or decrease re-plans the straight part being executed from the current position and speed
//     (a decrease brakes at once at A_max,i, and where braking cannot reach the new cap by the next
//     corner, the corner is taken at the lowest speed the limits allow and braking continues);
//   - stop (3.2): every cap becomes 0: brake on the path to rest as soon as the limits allow,
//     across corners when one segment is not enough; on a straight part the stopping distance is
//     v^2 / (2 A_max,i);
//   - resume (feed hold / cycle start, beyond the paper): re-plan from rest where it stopped, to
//     the same end.
// A command takes effect at the next sample. In a straight part the rest of it is re-planned; in a
// transition under way the parabola's geometry is kept and, when the command lowers the speed,
// traversed with a time scale that brakes (or, on resume, speeds up again) as fast as every axis
// allows; where the lateral acceleration of the parabola leaves an axis no room (a symmetric
// 90-degree corner taken at its limit) braking starts when the transition ends.
//
// The caller drives it one sample per interpolation period (Ruckig-style): next_sample() returns
// the position at t = i T for i = 0, 1, 2, ... The first sample is the first position; once the
// stream is finished and the end reached, samples are exactly the last position and the status
// becomes Finished on the second of them, so a recorded trajectory ends with a sample at rest.
// next_sample() does not allocate and does not throw.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "mrtsltp/planner/duration_stats.hpp"
#include "mrtsltp/planner/limits.hpp"
#include "mrtsltp/planner/lookahead.hpp"
#include "mrtsltp/planner/segment.hpp"
#include "mrtsltp/planner/straight_profile.hpp"
#include "mrtsltp/planner/transition.hpp"

namespace mrtsltp::planner {

struct PlannerOptions {
  int lookahead = 100;    // k, segments in the window including the one being executed (>= 1)
  double period = 0.001;  // interpolation period T, seconds (> 0)
  // Largest distance (joint-space norm) of the path from a corner point; infinity: only the
  // paper's bound L_s <= min(L_i, L_{i+1}) / 2 applies.
  double max_corner_deviation = std::numeric_limits<double>::infinity();
  bool measure_replan_time = false;  // record the wall time of every window re-plan
  // Stop each reverse pass where it reproduces the previous window's bounds (exact, much faster);
  // false runs the full pass every time, which the tests use to check that both agree bit for bit.
  bool incremental_reverse_pass = true;
};

// Throws std::invalid_argument naming the option when it is out of range.
void validate(const PlannerOptions& options);

// Points closer than RealtimePlanner::kRepeatTolerance (relative to 1 + max |q_j|) are repeats:
// the planner merges them, since a zero-length segment has no direction cosines (eq. 1).
bool is_repeated_point(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b);

enum class PlannerStatus {
  Working,   // moving, or at rest at the end before the final sample
  Starved,   // at rest at the last known position, waiting for more positions
  Stopped,   // at rest after a stop command, waiting for resume()
  Finished,  // at rest at the last position of a finished stream; every later sample is the same
};

class RealtimePlanner {
 public:
  // See is_repeated_point.
  static constexpr double kRepeatTolerance = 1e-12;

  RealtimePlanner(const AxisLimits& limits, const PlannerOptions& options,
                  const Eigen::Ref<const Eigen::VectorXd>& start);

  int axes() const { return static_cast<int>(last_point_.size()); }
  const PlannerOptions& options() const { return options_; }

  // True when append() can take another position (the window is not full).
  bool can_append() const;
  // Appends the next position and the feed velocity V_F (generalized, > 0, infinity = none) of the
  // segment that ends at it. A repeated point is merged. Throws std::invalid_argument for a wrong
  // size or a value that is not finite, std::logic_error when full or after finish().
  void append(const Eigen::Ref<const Eigen::VectorXd>& position,
              double feed = std::numeric_limits<double>::infinity());
  // No more positions: the last one appended is the end of the trajectory.
  void finish();

  // Feed override factor F (3.1), kMinFeedOverride <= F <= kMaxFeedOverride; throws
  // std::invalid_argument otherwise. Takes effect as described above.
  void set_feed_override(double factor);
  double feed_override() const { return feed_override_; }
  void stop();    // stop command (3.2)
  void resume();  // after stop(): continue from rest to the same end
  bool stop_requested() const { return stop_requested_; }
  // Sample time at which the latest command took effect (the first re-plan after it); NaN while
  // it is pending or when there was none. The first sample that differs follows one period later.
  double last_command_effect_time() const { return command_effect_time_; }
  // Generalized path speed at the last sample, and the current segment's speed cap.
  double path_speed() const { return path_speed_; }
  double current_speed_cap() const { return count_ > 0 ? speed_cap(slot(0)) : 0.0; }

  static constexpr double kMinFeedOverride = 1e-3;
  static constexpr double kMaxFeedOverride = 100;

  // Writes the position at the next sample time into `out` (size axes()).
  PlannerStatus next_sample(Eigen::Ref<Eigen::VectorXd> out);

  // Time of the sample the next call to next_sample() returns.
  double next_sample_time() const { return static_cast<double>(sample_index_) * options_.period; }
  std::int64_t segments_appended() const { return segments_appended_; }
  std::int64_t segments_completed() const { return segments_completed_; }
  const DurationStats& replan_stats() const { return replan_stats_; }

 private:
  struct Slot {
    Eigen::VectorXd start;  // position at the segment's start
    Segment geometry;
    double feed = 0;        // V_F
    Corner end_corner;      // the corner with the next segment (valid if there is one)
    double end_bound = 0;   // U at end_corner from the last reverse pass that reached it
  };
  enum class Phase { Idle, Straight, Transition, Stopped, Done };

  Slot& slot(int i) { return slots_[static_cast<std::size_t>((front_ + i) % capacity())]; }
  const Slot& slot(int i) const {
    return slots_[static_cast<std::size_t>((front_ + i) % capacity())];
  }
  int capacity() const { return static_cast<int>(slots_.size()); }
  double speed_cap(const Slot& s) const;
  const Eigen::VectorXd& end_point(int i) const;

  // The scalars MSLTP needs of window segment j of a window of k segments.
  WindowSegment window_segment(int j, int k) const;
  // Reverse pass (2.4) over the window of k segments; returns U at the front segment's end corner.
  double reverse_pass_to_front(int k);
  // Plans the front segment's block from `start_speed_sq` at `start_offset` along the segment.
  void plan_block(double start_speed_sq, double start_offset);
  // Drops the finished front segment and starts the next block, or stops (Idle / Stopped / Done):
  // after the block as planned, or after `duration` ending at `end_speed` (a scaled transition).
  void advance_block();
  void advance_block(double duration, double end_speed, double end_radius);
  // The scaled traversal of a transition under way (see realtime.cpp).
  enum class ScaledEnd { None, Transition, AtRest };
  double corner_cap() const;
  void scaled_rate_bounds(double tau, double sigma, double& lo, double& hi) const;
  ScaledEnd advance_scaled(double local);
  // Re-plans the straight part being executed from the position and speed at a sample.
  void replan_straight_at(std::int64_t sample);
  // Time since the block's start at a sample; the block's start moved to a sample, or on by a
  // block's duration.
  double local_time(std::int64_t sample) const;
  void start_block_at(std::int64_t sample);
  void shift_block_start(double duration);
  void command_issued();
  void write_position(double local_time, Eigen::Ref<Eigen::VectorXd> out);

  AxisLimits limits_;
  PlannerOptions options_;
  std::vector<Slot> slots_;      // ring of capacity k + 1: the front segment and k ahead
  int front_ = 0;
  int count_ = 0;                // segments in the ring
  Eigen::VectorXd last_point_;   // end of the last appended segment (the start before any)
  Eigen::VectorXd final_position_;    // the last position appended, kept even when merged
  bool finished_ = false;

  // Absolute index of the last segment of the previous window (-1: none). The reverse pass of the
  // next window stops where it reproduces a bound of the previous one (see reverse_pass_to_front).
  std::int64_t previous_window_end_ = -1;

  // The block being executed.
  Phase phase_ = Phase::Idle;
  std::int64_t block_start_sample_ = 0;  // the block starts block_start_offset_ after this sample
  double block_start_offset_ = 0;
  double start_offset_ = 0;         // distance along the front segment where the straight part starts
  StraightProfile straight_;
  double corner_speed_ = 0;         // v_t at the front segment's end corner
  double transition_time_ = 0;      // t_m of that transition (0: none)
  bool window_was_short_ = false;   // planned with fewer than k segments known
  bool grew_since_plan_ = false;
  bool stops_in_segment_ = false;   // the straight part ends at rest before the segment's end
  bool scaled_ = false;             // the transition is being traversed with a time scale
  double scaled_tau_ = 0;           // its nominal time reached
  double scaled_sigma_ = 1;         // its time scale
  double scaled_local_ = 0;         // the block's local time at which tau and sigma hold
  Eigen::VectorXd hold_;            // position while Stopped

  double feed_override_ = 1;
  bool stop_requested_ = false;
  bool command_pending_ = false;    // a command arrived after the current block was planned
  double command_effect_time_;
  double current_time_ = 0;         // time of the sample being computed
  double path_speed_ = 0;

  std::int64_t sample_index_ = 0;
  int end_samples_ = 0;
  std::int64_t segments_appended_ = 0;
  std::int64_t segments_completed_ = 0;
  DurationStats replan_stats_;
};

}  // namespace mrtsltp::planner
