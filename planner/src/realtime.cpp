#include "mrtsltp/planner/realtime.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "block_clock.hpp"
#include "lookahead.hpp"
#include "scaled_transition.hpp"
#include "segment_window.hpp"
#include "speed_caps.hpp"
#include "straight_profile.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {

namespace {
constexpr int kMaxLookahead = 1 << 20;
}

void validate(const PlannerOptions& options) {
  if (options.lookahead < 1 || options.lookahead > kMaxLookahead) {
    throw std::invalid_argument("lookahead must be between 1 and " + std::to_string(kMaxLookahead) +
                                " segments, got " + std::to_string(options.lookahead));
  }
  if (!std::isfinite(options.period) || !(options.period > 0)) {
    throw std::invalid_argument("period must be a finite number of seconds > 0, got " +
                                std::to_string(options.period));
  }
  if (!(options.max_corner_deviation > 0)) {
    throw std::invalid_argument("max corner deviation must be > 0 (or infinity), got " +
                                std::to_string(options.max_corner_deviation));
  }
}

bool is_repeated_point(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) {
  const double scale = 1 + std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  return (a - b).norm() <= RealtimePlanner::kRepeatTolerance * scale;
}

// Everything behind the interface: the window of segments, the block being executed and the
// commands' state.
class RealtimePlanner::Impl {
 public:
  Impl(const AxisLimits& limits, const PlannerOptions& options, const Eigen::Ref<const Eigen::VectorXd>& start);

  bool can_append() const;
  void append(const Eigen::Ref<const Eigen::VectorXd>& position, double feed);
  void finish();
  void set_feed_override(double factor);
  void stop();
  void resume();
  PlannerStatus next_sample(Eigen::Ref<Eigen::VectorXd> out);
  int axes() const { return limits_.axes(); }

 private:
  friend class RealtimePlanner;
  using Slot = SegmentWindow::Slot;
  enum class Phase { Idle, Straight, Transition, Stopped, Done };

  double speed_cap(const Slot& s) const { return caps_.of(s.feed, s.geometry.max_velocity); }
  // Plans the front segment's block from `start_speed_sq` at `start_offset` along the segment.
  void plan_block(double start_speed_sq, double start_offset);
  // Drops the finished front segment and starts the next block, or stops (Idle / Stopped / Done):
  // after the block as planned, or after `duration` ending at `end_speed` (a scaled transition).
  void advance_block();
  void advance_block(double duration, double end_speed, double end_radius);
  // The cap on v_t of the front segment's end corner after the latest command.
  double corner_cap() const;
  // Advances the scaled traversal of the transition under way to the block's local time.
  ScaledTransition::End advance_scaled(double local);
  // Re-plans the straight part being executed from the position and speed at a sample.
  void replan_straight_at(std::int64_t sample);
  void command_issued();
  void write_position(double local_time, Eigen::Ref<Eigen::VectorXd> out);

  AxisLimits limits_;
  PlannerOptions options_;
  SegmentWindow window_;
  SpeedCaps caps_;

  // The block being executed.
  Phase phase_ = Phase::Idle;
  BlockClock clock_;
  double start_offset_ = 0;         // distance along the front segment where the straight part starts
  StraightProfile straight_;
  double corner_speed_ = 0;         // v_t at the front segment's end corner
  double transition_time_ = 0;      // t_m of that transition (0: none)
  bool stops_in_segment_ = false;   // the straight part ends at rest before the segment's end
  bool scaled_ = false;             // the transition is being traversed with a time scale
  ScaledTransition scaled_transition_;
  Eigen::VectorXd hold_;            // position while Stopped

  bool command_pending_ = false;    // a command arrived after the current block was planned
  double command_effect_time_;
  double current_time_ = 0;         // time of the sample being computed
  double path_speed_ = 0;

  std::int64_t sample_index_ = 0;
  int end_samples_ = 0;
  DurationStats replan_stats_;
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
      clock_(options.period),
      hold_(start),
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
  if (!std::isfinite((position - window_.last_point()).norm())) {
    throw std::invalid_argument("segment length overflows");
  }
  window_.append(position, feed);
}

void RealtimePlanner::Impl::finish() { window_.finish(); }

void RealtimePlanner::Impl::command_issued() {
  command_pending_ = true;
  command_effect_time_ = std::numeric_limits<double>::quiet_NaN();
  window_.forget_previous_window();
}

void RealtimePlanner::Impl::set_feed_override(double factor) {
  if (!(factor >= kMinFeedOverride && factor <= kMaxFeedOverride)) {
    throw std::invalid_argument("feed override must be between " + std::to_string(kMinFeedOverride) +
                                " and " + std::to_string(kMaxFeedOverride) + ", got " + std::to_string(factor));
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

void RealtimePlanner::Impl::plan_block(double start_speed_sq, double start_offset) {
  if (caps_.stop && start_speed_sq == 0) {
    // Already at rest: a stop holds here (a zero-speed profile would skip the segment).
    start_offset_ = start_offset;
    hold_ = window_.slot(0).start + window_.slot(0).geometry.direction * start_offset;
    phase_ = Phase::Stopped;
    return;
  }
  const auto clock_start = options_.measure_replan_time ? std::chrono::steady_clock::now()
                                                        : std::chrono::steady_clock::time_point{};
  const int k = std::min(window_.count(), options_.lookahead);
  const double front_bound = window_.reverse_pass(k, caps_);
  const WindowSegment front_segment = window_.window_segment(0, k, caps_);
  const double end_speed_sq = forward_bound(front_segment, start_speed_sq, start_offset, front_bound);

  const Slot& front = window_.slot(0);
  const double end_radius = front_segment.end_radius_per_speed_sq * end_speed_sq;
  const double straight_length = front.geometry.length - start_offset - end_radius;
  straight_ = plan_straight(straight_length, start_speed_sq, end_speed_sq, speed_cap(front),
                            front.geometry.max_acceleration);
  // A stop that ends within this segment: no transition; the block ends at rest (Stopped).
  stops_in_segment_ = caps_.stop && straight_.length < straight_length;
  corner_speed_ = stops_in_segment_ ? 0.0 : std::sqrt(end_speed_sq);
  transition_time_ = k > 1 ? transition_duration(front.end_corner, corner_speed_) : 0.0;
  start_offset_ = start_offset;
  phase_ = Phase::Straight;
  if (command_pending_) {
    command_pending_ = false;
    command_effect_time_ = current_time_;
  }
  if (options_.measure_replan_time) {
    replan_stats_.add(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count());
  }
}

void RealtimePlanner::Impl::advance_block() {
  const double end_speed = corner_speed_;
  const double end_radius = end_speed > 0 ? transition_radius(window_.slot(0).end_corner, end_speed) : 0.0;
  advance_block(straight_.duration() + transition_time_, end_speed, end_radius);
}

void RealtimePlanner::Impl::advance_block(double duration, double end_speed, double end_radius) {
  scaled_ = false;
  if (stops_in_segment_) {
    start_offset_ += straight_.length;
    if (!caps_.stop) {  // resumed while braking to the stop: go on from rest here
      clock_.shift(duration);
      plan_block(0, start_offset_);
      return;
    }
    hold_ = window_.slot(0).start + window_.slot(0).geometry.direction * start_offset_;
    phase_ = Phase::Stopped;
    return;
  }
  window_.drop_front();
  if (window_.count() == 0) {
    phase_ = window_.finished() ? Phase::Done : Phase::Idle;
    return;
  }
  clock_.shift(duration);
  if (caps_.stop && end_speed == 0) {
    hold_ = window_.slot(0).start;  // stopped exactly at the corner point
    start_offset_ = 0;
    phase_ = Phase::Stopped;
    return;
  }
  plan_block(end_speed * end_speed, end_radius);
}

void RealtimePlanner::Impl::replan_straight_at(std::int64_t sample) {
  const double local = clock_.local_time(sample);
  const double offset = start_offset_ + straight_.distance_at(local);
  const double speed = straight_.speed_at(local);
  clock_.start_at(sample);
  plan_block(speed * speed, offset);
}

double RealtimePlanner::Impl::corner_cap() const {
  if (caps_.stop) return 0;
  return window_.count() > 1 ? std::min(speed_cap(window_.slot(0)), speed_cap(window_.slot(1))) : 0.0;
}

ScaledTransition::End RealtimePlanner::Impl::advance_scaled(double local) {
  const Slot& front = window_.slot(0);
  const ScaledTransition::Parabola parabola{front.geometry, front.end_corner, corner_speed_, transition_time_};
  const double target = std::min(1.0, corner_cap() / corner_speed_);
  return scaled_transition_.advance(local, target, parabola, limits_.max_acceleration, options_.period);
}

void RealtimePlanner::Impl::write_position(double local_time, Eigen::Ref<Eigen::VectorXd> out) {
  const Slot& front = window_.slot(0);
  if (phase_ == Phase::Straight) {
    const double s = start_offset_ + straight_.distance_at(local_time);
    out = front.start + front.geometry.direction * s;
    path_speed_ = straight_.speed_at(local_time);
  } else {
    path_speed_ = corner_speed_ * (scaled_ ? scaled_transition_.sigma() : 1.0);
    const double tau =
        scaled_ ? scaled_transition_.tau() : std::min(local_time - straight_.duration(), transition_time_);
    transition_position(window_.end_point(0), front.geometry, front.end_corner, corner_speed_, tau, out);
  }
}

PlannerStatus RealtimePlanner::Impl::next_sample(Eigen::Ref<Eigen::VectorXd> out) {
  const std::int64_t sample = sample_index_++;
  const double t = static_cast<double>(sample) * options_.period;
  current_time_ = t;
  if (phase_ == Phase::Idle && window_.count() == 0 && window_.finished()) phase_ = Phase::Done;
  if (phase_ == Phase::Stopped && !caps_.stop && scaled_) {
    phase_ = Phase::Transition;  // resume inside the transition it stopped in
    scaled_transition_.resume_at(clock_.local_time(sample));
  }
  if ((phase_ == Phase::Idle && window_.count() > 0 && !caps_.stop) || (phase_ == Phase::Stopped && !caps_.stop)) {
    // Start from rest now (not when the previous block ended): after waiting for positions, or on
    // resume after a stop, from where the robot stands.
    clock_.start_at(sample);
    plan_block(0, phase_ == Phase::Stopped ? start_offset_ : 0.0);
  }
  const bool in_straight = phase_ == Phase::Straight && clock_.local_time(sample) < straight_.duration();
  // Re-plan the straight part being executed when more of the path became known than when it was
  // planned (the window's end moved), or a command arrived.
  if (in_straight && (command_pending_ || window_.grew_since_short_plan())) replan_straight_at(sample);
  while (phase_ == Phase::Straight || phase_ == Phase::Transition) {
    const double local = clock_.local_time(sample);
    if (phase_ == Phase::Straight && local >= straight_.duration()) phase_ = Phase::Transition;
    if (phase_ == Phase::Transition && !scaled_ && command_pending_ && corner_speed_ > 0 &&
        corner_cap() < corner_speed_ && local < straight_.duration() + transition_time_) {
      // A command that lowers the speed arrived during the transition: brake on its parabola.
      scaled_ = true;
      scaled_transition_.begin(local, local - straight_.duration());
    }
    if (phase_ == Phase::Transition && scaled_) {
      if (command_pending_) {
        command_pending_ = false;
        command_effect_time_ = t;
      }
      const ScaledTransition::End end = advance_scaled(local);
      if (end == ScaledTransition::End::Transition) {
        const double radius = transition_radius(window_.slot(0).end_corner, corner_speed_);  // as committed
        advance_block(scaled_transition_.local(), corner_speed_ * scaled_transition_.sigma(), radius);
        continue;
      }
      if (end == ScaledTransition::End::AtRest) {
        transition_position(window_.end_point(0), window_.slot(0).geometry, window_.slot(0).end_corner, corner_speed_,
                            scaled_transition_.tau(), hold_);
        phase_ = Phase::Stopped;
        continue;
      }
    }
    if (phase_ == Phase::Transition && !scaled_ && local >= straight_.duration() + transition_time_) {
      advance_block();
      continue;
    }
    write_position(local, out);
    return PlannerStatus::Working;
  }
  path_speed_ = 0;
  if (command_pending_) {
    command_pending_ = false;  // at rest: nothing to re-plan until a block starts again
    command_effect_time_ = t;
  }
  if (phase_ == Phase::Stopped) {
    out = hold_;
    return PlannerStatus::Stopped;
  }
  if (phase_ == Phase::Idle) {
    // At rest where the front segment starts: the first position before any motion (a stop at
    // t = 0 holds it), or the last known position while starved (then the ring is empty).
    out = window_.count() > 0 ? window_.slot(0).start : window_.last_point();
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
PlannerStatus RealtimePlanner::next_sample(Eigen::Ref<Eigen::VectorXd> out) { return impl_->next_sample(out); }
double RealtimePlanner::next_sample_time() const {
  return static_cast<double>(impl_->sample_index_) * impl_->options_.period;
}
std::int64_t RealtimePlanner::segments_appended() const { return impl_->window_.segments_appended(); }
std::int64_t RealtimePlanner::segments_completed() const { return impl_->window_.segments_completed(); }
const DurationStats& RealtimePlanner::replan_stats() const { return impl_->replan_stats_; }

}  // namespace mrtsltp::planner
