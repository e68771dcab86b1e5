#include "mrtsltp/planner/realtime.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "block.hpp"
#include "geometric_blend.hpp"
#include "lookahead.hpp"
#include "scaled_transition.hpp"
#include "segment_window.hpp"
#include "speed_caps.hpp"
#include "straight_profile.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {

void validate(const PlannerOptions& options) {
  if (options.lookahead != kAdaptiveLookahead &&
      (options.lookahead < 1 || options.lookahead > kMaxLookahead)) {
    throw std::invalid_argument("lookahead must be between 1 and " + std::to_string(kMaxLookahead) +
                                " segments (or adaptive), got " +
                                std::to_string(options.lookahead));
  }
  if (options.max_lookahead < 2 || options.max_lookahead > kMaxLookahead) {
    throw std::invalid_argument("the adaptive look-ahead's cap must be between 2 and " +
                                std::to_string(kMaxLookahead) + " segments, got " +
                                std::to_string(options.max_lookahead));
  }
  if (!std::isfinite(options.period) || !(options.period > 0)) {
    throw std::invalid_argument("period must be a finite number of seconds > 0, got " +
                                std::to_string(options.period));
  }
  if (!(options.corner_tolerance > 0)) {
    throw std::invalid_argument("corner tolerance must be > 0 (or infinity), got " +
                                std::to_string(options.corner_tolerance));
  }
}

const char* blend_name(Blend blend) {
  switch (blend) {
    case Blend::Paper: return "paper";
    case Blend::Geometric: return "geometric";
  }
  return "?";
}

std::optional<Blend> blend_named(const std::string& name) {
  for (const Blend blend : {Blend::Paper, Blend::Geometric})
    if (name == blend_name(blend)) return blend;
  return std::nullopt;
}

bool is_repeated_point(const Eigen::Ref<const Eigen::VectorXd>& a,
                       const Eigen::Ref<const Eigen::VectorXd>& b) {
  const double scale = 1 + std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  return (a - b).norm() <= RealtimePlanner::kRepeatTolerance * scale;
}

// Everything behind the interface: the window of segments (buffer 2), the block being executed
// and the commands' state.
class RealtimePlanner::Impl {
 public:
  Impl(const AxisLimits& limits, const PlannerOptions& options,
       const Eigen::Ref<const Eigen::VectorXd>& start);

  bool can_append() const;
  void append(const Eigen::Ref<const Eigen::VectorXd>& position, double feed);
  void finish();
  void set_feed_override(double factor);
  void stop();
  void resume();
  PlannerStatus next_sample(Eigen::Ref<Eigen::VectorXd> out) noexcept;
  int axes() const { return limits_.axes(); }

 private:
  friend class RealtimePlanner;
  using Slot = SegmentWindow::Slot;

  double speed_cap(const Slot& s) const { return caps_.of(s.feed, s.geometry.max_velocity); }
  // Plans the front segment's block from `start_speed_sq` at `start_offset` along the segment.
  void plan_block(double start_speed_sq, double start_offset);
  void plan_blend(double entry_speed_sq, int k, double u_start = 0);
  void resume_blend_at(std::int64_t sample);
  void stop_in_transition(double tau);
  void rest_inside_blend(std::int64_t sample);
  // Where the next segment's block starts after the front segment's transition as committed.
  double transition_end_radius() const;
  // Drops the finished front segment and starts the next block, or comes to rest (Idle, Stopped
  // or Done): after the transition as planned, or after `duration` ending at `end_speed` (a
  // scaled transition).
  void advance_block();
  void advance_block(double duration, double end_speed, double end_radius);
  // A StraightToRest block ended at rest: hold there, or go on from there after a resume.
  void end_block_at_rest();
  // Holds at rest at `position`.
  void hold_at(const Eigen::Ref<const Eigen::VectorXd>& position, BlockState state);
  // The cap on v_t of the front segment's end corner after the latest command.
  double corner_cap() const;
  // Advances the scaled traversal of the transition under way to the block's local time.
  ScaledTransition::End advance_scaled(double local);
  // Re-plans the straight part being executed from the position and speed at a sample.
  void replan_straight_at(std::int64_t sample);
  // True when no command can change the block from its local time on: see the definition.
  bool forced_to_rest(double local) const;
  void command_issued();
  void command_answered(double time);
  // Throws std::invalid_argument when the segment to `position` cannot be planned exactly.
  void check_representable(const Eigen::Ref<const Eigen::VectorXd>& position, double length,
                           double feed) const;

  AxisLimits limits_;
  PlannerOptions options_;
  SegmentWindow window_;
  SpeedCaps caps_;
  Block block_;

  bool command_pending_ = false;  // a command arrived after the current block was planned
  double command_effect_time_;
  double current_time_ = 0;  // time of the sample being computed
  double path_speed_ = 0;

  std::int64_t sample_index_ = 0;
  int end_samples_ = 0;
  DurationStats replan_stats_;
  TransitionObserver* observer_ = nullptr;
};

namespace {

// The constructor's checks, made before the window is allocated.
const PlannerOptions& checked(const AxisLimits& limits, const PlannerOptions& options,
                              const Eigen::Ref<const Eigen::VectorXd>& start) {
  validate(limits);
  validate(options);
  if (start.size() != limits.axes()) {
    throw std::invalid_argument("the start position has " + std::to_string(start.size()) +
                                " axes but the limits have " + std::to_string(limits.axes()));
  }
  if (!start.allFinite()) throw std::invalid_argument("the start position is not finite");
  return options;
}

}  // namespace

RealtimePlanner::Impl::Impl(const AxisLimits& limits, const PlannerOptions& options,
                            const Eigen::Ref<const Eigen::VectorXd>& start)
    : limits_(limits),
      options_(checked(limits, options, start)),
      window_(limits_, options_, start),
      block_(options.period, start),
      command_effect_time_(std::numeric_limits<double>::quiet_NaN()) {}

bool RealtimePlanner::Impl::can_append() const { return !window_.finished() && !window_.full(); }

void RealtimePlanner::Impl::append(const Eigen::Ref<const Eigen::VectorXd>& position, double feed) {
  if (window_.finished()) throw std::logic_error("append() after finish()");
  if (window_.full()) throw std::logic_error("append() on a full window; check can_append()");
  if (position.size() != axes()) {
    throw std::invalid_argument("position has " + std::to_string(position.size()) +
                                " axes, expected " + std::to_string(axes()));
  }
  if (!position.allFinite()) throw std::invalid_argument("position is not finite");
  if (std::isnan(feed) || !(feed > 0)) {
    throw std::invalid_argument("feed velocity must be > 0, got " + std::to_string(feed));
  }
  const double length = (position - window_.last_point()).norm();
  if (!std::isfinite(length)) throw std::invalid_argument("segment length overflows");
  if (!is_repeated_point(position, window_.last_point()))
    check_representable(position, length, feed);
  // An adaptive window learns whether it needs more from the reverse pass, which runs as segments
  // arrive (in batches, incrementally).
  if (window_.append(position, feed) && window_.adaptive())
    window_.update_bounds_after_append(caps_);
}

// A segment the plan can represent (issue 11: --vmax 1e-300 planned nothing). Its lowest speed
// cap, at the lowest feed override, must square to a normal double (speed_is_representable: the
// axes' V_max are checked at construction, the feed here), and its slowest traversal, from rest
// to rest at that cap (L / v + v / A, the trapezoid of eq. 14-16; any faster cap or a start at
// speed takes less), must last at most 2^53 periods, so that the block clock's sample counts and
// times within the block stay exact integers and doubles (block_clock.hpp). V_i and A_i are those
// of eq. 3, computed here without the segment's direction vector (append must not allocate).
void RealtimePlanner::Impl::check_representable(const Eigen::Ref<const Eigen::VectorXd>& position,
                                                double length, double feed) const {
  if (!speed_is_representable(feed)) {
    throw std::invalid_argument("feed velocity " + std::to_string(feed) +
                                " is below the lowest speed the planner can represent, 1.5e-151");
  }
  double speed = feed, accel = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd& from = window_.last_point();
  for (Eigen::Index j = 0; j < position.size(); ++j) {
    const double share = std::abs(position[j] - from[j]) / length;  // |R_ij|
    if (share == 0) continue;
    speed = std::min(speed, limits_.max_velocity[j] / share);
    accel = std::min(accel, limits_.max_acceleration[j] / share);
  }
  const double slowest = kMinFeedOverride * speed;
  const double duration = length / slowest + slowest / accel;
  constexpr double kMaxPeriods = 9007199254740992.0;  // 2^53
  if (!(duration <= kMaxPeriods * options_.period)) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "the segment would take up to %.3g s at the lowest feed override, more than 2^53 "
                  "periods of %.3g s: V_max, A_max, the feed or the period is too small for it",
                  duration, options_.period);
    throw std::invalid_argument(text);
  }
}

void RealtimePlanner::Impl::finish() { window_.finish(); }

void RealtimePlanner::Impl::command_issued() {
  command_pending_ = true;
  command_effect_time_ = std::numeric_limits<double>::quiet_NaN();
  window_.forget_previous_window();
}

void RealtimePlanner::Impl::command_answered(double time) {
  if (!command_pending_) return;
  command_pending_ = false;
  command_effect_time_ = time;
}

void RealtimePlanner::Impl::set_feed_override(double factor) {
  if (!(factor >= kMinFeedOverride && factor <= kMaxFeedOverride)) {
    throw std::invalid_argument(
        "feed override must be between " + std::to_string(kMinFeedOverride) + " and " +
        std::to_string(kMaxFeedOverride) + ", got " + std::to_string(factor));
  }
  caps_.feed_override = factor;
  command_issued();
}

void RealtimePlanner::Impl::stop() {
  caps_.stop = true;
  command_issued();
}

void RealtimePlanner::Impl::resume() {
  caps_.stop = false;
  command_issued();
}

void RealtimePlanner::Impl::hold_at(const Eigen::Ref<const Eigen::VectorXd>& position,
                                    BlockState state) {
  block_.hold = position;
  block_.state = state;
}

void RealtimePlanner::Impl::plan_block(double start_speed_sq, double start_offset) {
  const Slot& front = window_.slot(0);
  if (caps_.stop && start_speed_sq == 0) {
    // Already at rest: a stop holds here (a zero-speed profile would skip the segment).
    block_.start_offset = start_offset;
    hold_at(front.start + front.geometry.direction * start_offset, BlockState::Stopped);
    return;
  }
  const auto clock_start = options_.measure_replan_time ? std::chrono::steady_clock::now()
                                                        : std::chrono::steady_clock::time_point{};
  const int k = window_.window_size();
  const double front_bound = window_.reverse_pass(k, caps_);
  const bool geometric = options_.blend == Blend::Geometric && k > 1 && front.end_corner.leg > 0;
  // With the geometric blend, a front segment that ends the window rests before its end
  // (SegmentWindow::rest_leg); once there, it waits for positions (Idle) until it can go on.
  const double rest_leg = k == 1 ? window_.rest_leg(0) : 0.0;
  if (rest_leg > 0 && start_speed_sq == 0 && start_offset >= front.geometry.length - rest_leg) {
    block_.start_offset = start_offset;
    hold_at(front.start + front.geometry.direction * start_offset, BlockState::Idle);
    return;
  }
  WindowSegment front_segment = window_.window_segment(0, k, caps_);
  if (options_.blend == Blend::Geometric) {
    // The blend's legs are fixed: the straight part ends where the blend begins (or where the
    // window's end rests, or at the corner point of collinear segments), at any speed.
    front_segment.length -= geometric ? front.end_corner.leg : rest_leg;
    front_segment.end_radius_per_speed_sq = 0;
  }
  const double end_speed_sq =
      forward_bound(front_segment, start_speed_sq, start_offset, front_bound);

  const double end_radius = options_.blend == Blend::Geometric
                                ? (geometric ? front.end_corner.leg : rest_leg)
                                : front_segment.end_radius_per_speed_sq * end_speed_sq;
  const double straight_length = front.geometry.length - start_offset - end_radius;
  block_.straight = plan_straight(straight_length, start_speed_sq, end_speed_sq, speed_cap(front),
                                  front.geometry.max_acceleration);
  // A stop that ends within this segment: no transition; the block ends at rest (for a geometric
  // blend also where it begins: a traversal from rest to rest would never end).
  const bool stops_in_segment =
      rest_leg > 0 || (caps_.stop && (block_.straight.length < straight_length ||
                                      (geometric && end_speed_sq == 0)));
  block_.corner_speed = stops_in_segment ? 0.0 : std::sqrt(end_speed_sq);
  block_.end_leg = 0;
  block_.transition_time = 0;
  if (geometric && !stops_in_segment) {
    plan_blend(end_speed_sq, k);
  } else if (options_.blend == Blend::Paper && k > 1) {
    block_.transition_time = transition_duration(front.end_corner, block_.corner_speed);
  }
  block_.start_offset = start_offset;
  block_.state = stops_in_segment ? BlockState::StraightToRest : BlockState::Straight;
  block_.rest_for_stop = stops_in_segment && rest_leg == 0;
  command_answered(current_time_);
  if (options_.measure_replan_time) {
    replan_stats_.add(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count());
  }
}

// The knots of the geometric blend at the front segment's end corner, entered at entry_speed_sq
// at u_start (0, or where a stop left it at rest). Under a stop its caps are 0: the knots brake as
// hard as the axes allow and the traversal may end at rest inside the curve (BlendKnots::last).
void RealtimePlanner::Impl::plan_blend(double entry_speed_sq, int k, double u_start) {
  const Slot& front = window_.slot(0);
  const double next_bound = k > 2 ? window_.slot(1).end_bound : 0.0;
  const GeometricBlend blend(front.geometry, front.end_corner, limits_);
  block_.end_leg = front.end_corner.leg;
  const KnotCaps caps = window_.knot_caps(0, caps_);
  const double exit_bound = window_.blend_exit_bound(0, k, next_bound);
  block_.knots = u_start == 0 ? blend.plan(entry_speed_sq, caps, exit_bound, window_.blend_reach(0))
                              : blend.plan_from_rest(u_start, caps, exit_bound);
  block_.transition_time = blend.duration(block_.knots);
}

// A resume where a stop left the robot at rest inside a geometric blend: its rest from there, as
// a new traversal from rest (the one planned under the stop was braking to rest).
void RealtimePlanner::Impl::resume_blend_at(std::int64_t sample) {
  const int k = window_.window_size();
  window_.reverse_pass(k, caps_);
  block_.clock.start_at(sample);
  block_.straight = StraightProfile{};
  block_.corner_speed = 0;
  plan_blend(0, k, block_.stop_u);
  block_.state = BlockState::Transition;
  command_answered(current_time_);
}

// The geometric blend's knots, planned under a stop, end at rest inside the curve: hold there, or
// go on from there at once if a resume came while it braked.
void RealtimePlanner::Impl::rest_inside_blend(std::int64_t sample) {
  stop_in_transition(block_.transition_time);
  if (!caps_.stop) resume_blend_at(sample);
}

// At rest inside the transition, at `tau` of its traversal: hold there until a resume.
void RealtimePlanner::Impl::stop_in_transition(double tau) {
  Block& b = block_;
  const Slot& front = window_.slot(0);
  if (b.geometric()) {
    const GeometricBlend blend(front.geometry, front.end_corner, limits_);
    const GeometricBlend::State state = blend.state_at(b.knots, tau);
    b.stop_u = state.u;
    blend.position(window_.end_point(0), state, b.hold);
  } else {
    transition_position(window_.end_point(0), front.geometry, front.end_corner, b.corner_speed, tau,
                        b.hold);
  }
  b.state = BlockState::StoppedInTransition;
}

void RealtimePlanner::Impl::advance_block() {
  advance_block(block_.straight.duration() + block_.transition_time, block_.exit_speed(),
                transition_end_radius());
}

double RealtimePlanner::Impl::transition_end_radius() const {
  if (options_.blend == Blend::Geometric) return block_.end_leg;  // 0: no blend at this corner
  return block_.corner_speed > 0
             ? transition_radius(window_.slot(0).end_corner, block_.corner_speed)
             : 0.0;
}

void RealtimePlanner::Impl::advance_block(double duration, double end_speed, double end_radius) {
  window_.drop_front();
  if (window_.count() == 0) {
    block_.start_offset = 0;
    block_.hold = window_.last_point();
    block_.state = window_.finished() ? BlockState::Done : BlockState::Idle;
    return;
  }
  block_.clock.shift(duration);
  if (caps_.stop && end_speed == 0) {
    // Stopped where the transition ended: the corner point, or a geometric blend's end.
    block_.start_offset = end_radius;
    const Slot& front = window_.slot(0);
    hold_at(front.start + front.geometry.direction * end_radius, BlockState::Stopped);
    return;
  }
  plan_block(end_speed * end_speed, end_radius);
}

void RealtimePlanner::Impl::end_block_at_rest() {
  block_.start_offset += block_.straight.length;
  if (!caps_.stop) {  // resumed while braking to the stop: go on from rest here
    block_.clock.shift(block_.straight.duration());
    plan_block(0, block_.start_offset);
    return;
  }
  const Slot& front = window_.slot(0);
  hold_at(front.start + front.geometry.direction * block_.start_offset, BlockState::Stopped);
}

void RealtimePlanner::Impl::replan_straight_at(std::int64_t sample) {
  const double local = block_.clock.local_time(sample);
  const double offset = block_.start_offset + block_.straight.distance_at(local);
  const double speed = block_.straight.speed_at(local);
  block_.clock.start_at(sample);
  plan_block(speed * speed, offset);
}

// The block brakes at A_max,i to rest at the end of the window's last segment: no command can
// change that (no cap lets it brake harder, and the window ends at rest, U_k = 0 in 2.4, whatever
// the caps), so a re-plan would only recompute it, from the offset and the speed at the sample.
// Correction (the soak, seed 1 012 224): that recomputation is not harmless. Case 1 of 2.5 takes
// as given that v_s can slow down to v_t (v_s^2 <= v_t^2 + 2 A L_c), but the remaining length
// L - offset is a difference of distances along the segment, off by a fraction of an ulp of L
// however slow the block has become. There (k = 1, an override 0.09 ms before a reversal, L =
// 0.188) 2 A (L - offset) fell short of v^2 = 3.6e-6 by 3.7e-16, L - offset by 0.31 ulp of L;
// forward_bound's (dec) lower bound kept that excess as the end speed^2, the segment ended at
// 1.9e-8 instead of at rest, and the reversal after it flipped the velocity within one period:
// A_max was broken by 1.6e-6 relative. Still needed after forward_bound's own correction (the
// plan_fuzzer finding): that one drops an excess within 1e-12 (v^2 + 2 A (L - offset)), a rounding
// relative to the motion left, 7.2e-18 here, 51 times below this excess. Nor would an allowance
// scaled by L do (tried): dropping the excess, plan_straight stretches the braking rate by
// excess / (2 A (L - offset)), 1.0e-6 relative (6.2e-15 over 6.1e-9, 3 us before rest) at seed 13
// of RealtimeCommands.CommandsInTheLastPeriodsOfBrakingToRest.... The state at the sample is
// itself off the braking parabola by rounding, so no re-plan from it both ends at rest and keeps
// A_max. Without this case that test and the seed's fail. Kept as planned, the block ends exactly
// at rest.
// The same holds for a block braking to rest under a stop (only a resume changes it) and, with
// the geometric blend, for one braking to rest where the window ends before its segment's end
// (SegmentWindow::rest_leg): the soak found the same excess there (seed 1 000 201, an override
// while braking to a stop before a blend: the blend was entered at 7e-20 and, capped at that
// entry under the stop, would have taken 3e5 s after the resume).
bool RealtimePlanner::Impl::forced_to_rest(double local) const {
  if (!block_.straight.brakes_to_rest_from(local)) return false;
  if (block_.state == BlockState::Straight) return window_.window_size() == 1;
  return block_.state == BlockState::StraightToRest && (caps_.stop || !block_.rest_for_stop);
}

double RealtimePlanner::Impl::corner_cap() const {
  if (caps_.stop) return 0;
  return window_.count() > 1 ? std::min(speed_cap(window_.slot(0)), speed_cap(window_.slot(1)))
                             : 0.0;
}

ScaledTransition::End RealtimePlanner::Impl::advance_scaled(double local) {
  const Slot& front = window_.slot(0);
  const double target = std::min(1.0, corner_cap() / block_.transition_peak_speed());
  if (block_.geometric()) {
    const GeometricBlend blend(front.geometry, front.end_corner, limits_);
    const ScaledTransition::BlendTraversal traversal(blend, block_.knots, axes());
    return block_.scaled.advance(local, target, traversal, limits_.max_acceleration,
                                 options_.period);
  }
  const ScaledTransition::Parabola parabola(front.geometry, front.end_corner, block_.corner_speed,
                                            block_.transition_time);
  return block_.scaled.advance(local, target, parabola, limits_.max_acceleration, options_.period);
}

PlannerStatus RealtimePlanner::Impl::next_sample(Eigen::Ref<Eigen::VectorXd> out) noexcept {
  const std::int64_t sample = sample_index_++;
  const double t = static_cast<double>(sample) * options_.period;
  current_time_ = t;
  Block& b = block_;
  if (b.state == BlockState::Idle && window_.count() == 0 && window_.finished())
    b.state = BlockState::Done;
  if (b.state == BlockState::StoppedInTransition && !caps_.stop) {
    // Resume inside the transition it stopped in: the paper's parabola with the time scale that
    // stopped it, the geometric blend with a traversal re-planned from rest.
    if (b.geometric()) {
      resume_blend_at(sample);
    } else {
      b.state = BlockState::ScaledTransition;
      b.scaled.resume_at(b.clock.local_time(sample));
    }
  }
  if ((b.state == BlockState::Idle && window_.count() > 0 && !caps_.stop) ||
      (b.state == BlockState::Stopped && !caps_.stop)) {
    // Start from rest now (not when the previous block ended): after waiting for positions, or on
    // resume after a stop, from where the robot stands.
    b.clock.start_at(sample);
    plan_block(0, b.start_offset);
  }
  // Re-plan the straight part being executed when more of the path became known than when it was
  // planned (the window's end moved), or a command arrived and can change it.
  if (b.on_straight() && b.clock.local_time(sample) < b.straight.duration()) {
    // More positions do not change a block braking to rest for a stop.
    const bool stopping = b.state == BlockState::StraightToRest && caps_.stop;
    if ((window_.grew_since_short_plan() && !stopping) ||
        (command_pending_ && !forced_to_rest(b.clock.local_time(sample)))) {
      replan_straight_at(sample);
    } else if (command_pending_) {
      command_answered(t);  // the motion is already what the command asks
    }
  }
  while (b.moving()) {
    const double local = b.clock.local_time(sample);
    if (b.state == BlockState::StraightToRest && local >= b.straight.duration()) {
      end_block_at_rest();
      continue;
    }
    if (b.state == BlockState::Straight && local >= b.straight.duration()) {
      b.state = BlockState::Transition;
      if (observer_ != nullptr && window_.count() > 1) {
        const double leg = transition_end_radius();
        observer_->transition_begun({window_.segments_completed(), leg, leg});
      }
    }
    const double transition_end = b.straight.duration() + b.transition_time;
    if (b.state == BlockState::Transition && command_pending_ && b.transition_peak_speed() > 0 &&
        corner_cap() < b.transition_peak_speed() && local < transition_end) {
      // A command that lowers the speed arrived during the transition: brake along it.
      b.state = BlockState::ScaledTransition;
      b.scaled.begin(local, local - b.straight.duration());
    }
    if (b.state == BlockState::ScaledTransition) {
      command_answered(t);
      const ScaledTransition::End end = advance_scaled(local);
      if (end == ScaledTransition::End::Transition) {
        if (b.rests_inside_blend()) {
          rest_inside_blend(sample);
        } else {
          advance_block(b.scaled.local(), b.exit_speed() * b.scaled.sigma(),
                        transition_end_radius());  // as committed
        }
        continue;
      }
      if (end == ScaledTransition::End::AtRest) {
        stop_in_transition(b.scaled.tau());
        continue;
      }
    }
    if (b.state == BlockState::Transition && local >= transition_end) {
      if (b.rests_inside_blend()) {
        rest_inside_blend(sample);
      } else {
        advance_block();
      }
      continue;
    }
    path_speed_ = b.position(window_.slot(0), window_.end_point(0), limits_, local, out);
    return PlannerStatus::Working;
  }
  path_speed_ = 0;
  command_answered(t);  // at rest: nothing to re-plan until a block starts again
  if (b.stopped()) {
    out = b.hold;
    return PlannerStatus::Stopped;
  }
  if (b.state == BlockState::Idle) {
    // At rest where the front segment starts: the first position before any motion (a stop at
    // t = 0 holds it), or the last known position while starved (then the ring is empty).
    out = window_.count() > 0 ? b.hold : window_.last_point();
    return caps_.stop ? PlannerStatus::Stopped : PlannerStatus::Starved;
  }
  // At the end: exactly the last position given, even when it was merged into the one before
  // (within kRepeatTolerance of it).
  out = window_.final_position();
  ++end_samples_;
  return end_samples_ >= 2 ? PlannerStatus::Finished : PlannerStatus::Working;
}

RealtimePlanner::RealtimePlanner(const AxisLimits& limits, const PlannerOptions& options,
                                 const Eigen::Ref<const Eigen::VectorXd>& start)
    : impl_(std::make_unique<Impl>(limits, options, start)) {}
RealtimePlanner::~RealtimePlanner() = default;
RealtimePlanner::RealtimePlanner(RealtimePlanner&&) noexcept = default;
RealtimePlanner& RealtimePlanner::operator=(RealtimePlanner&&) noexcept = default;

int RealtimePlanner::axes() const { return impl_->axes(); }
const PlannerOptions& RealtimePlanner::options() const { return impl_->options_; }
bool RealtimePlanner::can_append() const { return impl_->can_append(); }
void RealtimePlanner::append(const Eigen::Ref<const Eigen::VectorXd>& position, double feed) {
  impl_->append(position, feed);
}
void RealtimePlanner::finish() { impl_->finish(); }
void RealtimePlanner::set_feed_override(double factor) { impl_->set_feed_override(factor); }
double RealtimePlanner::feed_override() const { return impl_->caps_.feed_override; }
void RealtimePlanner::stop() { impl_->stop(); }
void RealtimePlanner::resume() { impl_->resume(); }
bool RealtimePlanner::stop_requested() const { return impl_->caps_.stop; }
double RealtimePlanner::last_command_effect_time() const { return impl_->command_effect_time_; }
double RealtimePlanner::path_speed() const { return impl_->path_speed_; }
double RealtimePlanner::current_speed_cap() const {
  return impl_->window_.count() > 0 ? impl_->speed_cap(impl_->window_.slot(0)) : 0.0;
}
PlannerStatus RealtimePlanner::next_sample(Eigen::Ref<Eigen::VectorXd> out) noexcept {
  return impl_->next_sample(out);
}
double RealtimePlanner::next_sample_time() const {
  return static_cast<double>(impl_->sample_index_) * impl_->options_.period;
}
std::int64_t RealtimePlanner::segments_appended() const {
  return impl_->window_.segments_appended();
}
std::int64_t RealtimePlanner::segments_completed() const {
  return impl_->window_.segments_completed();
}
int RealtimePlanner::window_peak() const { return impl_->window_.peak_count(); }
const DurationStats& RealtimePlanner::replan_stats() const { return impl_->replan_stats_; }
void RealtimePlanner::set_transition_observer(TransitionObserver* observer) {
  impl_->observer_ = observer;
}

}  // namespace mrtsltp::planner
