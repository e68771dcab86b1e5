// MRTSLTP, the paper's Algorithm 2 (section 4.2): the streaming planner.
//
// Positions arrive one by one (buffer 1 -> buffer 2 of the paper's Fig. 28). By default the
// look-ahead window adapts (PlannerOptions::lookahead = kAdaptiveLookahead): it takes positions
// until the front of the plan no longer depends on what lies beyond the window, that is until the
// reverse pass (2.4) reaches a corner whose bound is the same whatever follows (the window covers
// the braking distance from the highest speed the path allows, blends included), under a memory
// cap (PlannerOptions::max_lookahead). With a fixed k, as in the paper, the window is k segments:
// the front segment, being executed, and the k - 1 after it; the planner keeps k + 1 segments,
// the window and the one that enters it when the front segment is done. Either way memory is
// bounded by the window, not by the stream, and no more than the window ever needs to be known.
// Each time the robot finishes a block (the straight part of the front segment and the transition
// at its end), the front segment is dropped and MSLTP (planner/src/lookahead.hpp) re-plans the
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
// transition under way its curve is kept and, when the command lowers the speed, traversed with a
// time scale that brakes (or, on resume, speeds up again) as fast as every axis allows; where the
// lateral acceleration of the curve leaves an axis no room (a symmetric 90-degree corner taken at
// its limit) braking starts when the transition ends. The geometric blend (Blend::Geometric, the
// default) brakes its own knots under a stop and may come to rest inside its curve, whence a
// resume goes on; an override that raises the speed takes effect when its blend ends.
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
#include <memory>
#include <optional>
#include <string>

#include "mrtsltp/planner/duration_stats.hpp"
#include "mrtsltp/planner/limits.hpp"

namespace mrtsltp::planner {

// PlannerOptions::lookahead for a window that adapts to the path (the default).
inline constexpr int kAdaptiveLookahead = 0;
// The largest fixed k and the largest cap of an adaptive window.
inline constexpr int kMaxLookahead = 1 << 20;

// The transition at each corner (docs/planner.md).
enum class Blend {
  // The paper's parabola at constant speed v_t (sections 2.2-2.3, planner/src/transition.hpp):
  // its size is tied to the speed at the corner, L_s = c v_t^2.
  Paper,
  // The same quadratic curve with legs set by the geometry alone (half the shorter segment, or
  // less under corner_tolerance), traversed with a speed that changes within it
  // (planner/src/geometric_blend.hpp).
  Geometric,
};
// The name of the command line and the scenarios ("paper"), and back (nullopt: no such blend).
const char* blend_name(Blend blend);
std::optional<Blend> blend_named(const std::string& name);

struct PlannerOptions {
  // k: the look-ahead window in segments, the one being executed included (>= 1), or
  // kAdaptiveLookahead: as many as the plan's front depends on, taken in batches (up to an eighth
  // more, so that the reverse pass runs once per batch), at most max_lookahead.
  int lookahead = kAdaptiveLookahead;
  // The adaptive window's memory cap in segments (>= 2); its ring is allocated to it once, about
  // 24 n + 626 bytes per segment for n axes with the geometric blend (6.3 MB for 6 axes), 24 n +
  // 170 with the paper's (2.6 MB). Ignored with a fixed k.
  int max_lookahead = 8192;
  double period = 0.001;  // interpolation period T, seconds (> 0)
  // Largest distance (joint-space norm) of the path from a corner point; infinity: only the
  // paper's bound L_s <= min(L_i, L_{i+1}) / 2 applies.
  double corner_tolerance = std::numeric_limits<double>::infinity();
  Blend blend = Blend::Geometric;
  bool measure_replan_time = false;  // record the wall time of every window re-plan
  // Stop each reverse pass where it reproduces the previous window's bounds (exact, much faster);
  // false runs the full pass every time, which the tests use to check that both agree bit for bit.
  bool incremental_reverse_pass = true;
};

// Throws std::invalid_argument naming the option when it is out of range.
void validate(const PlannerOptions& options);

// Points closer than RealtimePlanner::kRepeatTolerance (relative to 1 + max |q_j|) are repeats:
// the planner merges them, since a zero-length segment has no direction cosines (eq. 1).
bool is_repeated_point(const Eigen::Ref<const Eigen::VectorXd>& a,
                       const Eigen::Ref<const Eigen::VectorXd>& b);

// A transition as the planner begins it (tests and analysis: e.g. rebuilding the geometric path
// the samples follow, tests/planner/time_optimal.hpp). Its path is the quadratic curve with control
// points q_c - leg_in R_i, q_c, q_c + leg_out R_{i+1} around the corner point q_c (transition.hpp);
// both legs are 0 where the planner passes the corner at rest or the segments are collinear.
struct TransitionTrace {
  std::int64_t segment = 0;  // the segment whose end corner it is, counted from 0 (repeats merged)
  double leg_in = 0;         // along the incoming segment, before the corner point
  double leg_out = 0;        // along the outgoing segment, after it
};

class TransitionObserver {
 public:
  // Called from next_sample() (noexcept): must not throw.
  virtual void transition_begun(const TransitionTrace& trace) = 0;

 protected:
  ~TransitionObserver() = default;
};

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
  ~RealtimePlanner();
  RealtimePlanner(RealtimePlanner&&) noexcept;
  RealtimePlanner& operator=(RealtimePlanner&&) noexcept;

  int axes() const;
  const PlannerOptions& options() const;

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
  double feed_override() const;
  void stop();    // stop command (3.2)
  void resume();  // after stop(): continue from rest to the same end
  bool stop_requested() const;
  // Sample time at which the latest command took effect (the first re-plan after it); NaN while
  // it is pending or when there was none. The first sample that differs follows one period later.
  double last_command_effect_time() const;
  // Generalized path speed at the last sample, and the current segment's speed cap.
  double path_speed() const;
  double current_speed_cap() const;

  static constexpr double kMinFeedOverride = 1e-3;
  static constexpr double kMaxFeedOverride = 100;

  // Writes the position at the next sample time into `out` (size axes()). Neither allocates nor
  // throws (tests/alloc counts operator new around it, and every command and append()).
  PlannerStatus next_sample(Eigen::Ref<Eigen::VectorXd> out) noexcept;

  // Time of the sample the next call to next_sample() returns.
  double next_sample_time() const;
  std::int64_t segments_appended() const;
  std::int64_t segments_completed() const;
  // The most segments the window held at once (with an adaptive window: the look-ahead it used).
  int window_peak() const;
  const DurationStats& replan_stats() const;
  // Tells `observer` (not owned; nullptr: none, the default) of every transition as it begins.
  void set_transition_observer(TransitionObserver* observer);

 private:
  // The window, the block being executed and the commands (realtime.cpp), allocated once by the
  // constructor so that this header holds the interface alone.
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrtsltp::planner
