// One CiA 402 drive in cyclic synchronous position mode (see drive.hpp for the cycle and the
// safe-enable rule).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "mrtsltp/sim/ethercat/counts.hpp"
#include "mrtsltp/sim/ethercat/drive.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

std::uint32_t cycles_of_ms(std::uint32_t ms, double cycle_time_s) {
  return static_cast<std::uint32_t>(std::llround(ms * 1e-3 / cycle_time_s));
}

// Rounds to the nearest integer of type Int, saturating at its range (NaN -> minimum).
template <typename Int>
Int saturate(double x) {
  constexpr double lo = std::numeric_limits<Int>::min(), hi = std::numeric_limits<Int>::max();
  if (!(x > lo)) return std::numeric_limits<Int>::min();
  if (x >= hi) return std::numeric_limits<Int>::max();
  return static_cast<Int>(std::llround(x));
}

}  // namespace

Drive::Drive(const DriveParameters& parameters, Axis& axis)
    : parameters_((validate(parameters), parameters)),
      axis_(&axis),
      counts_per_rad_(ethercat::counts_per_rad(parameters.encoder_bits, parameters.gear_ratio)),
      following_error_timeout_cycles_(
          cycles_of_ms(parameters.following_error_timeout_ms, parameters.cycle_time_s)),
      position_window_time_cycles_(
          cycles_of_ms(parameters.position_window_time_ms, parameters.cycle_time_s)) {}

void Drive::cycle(const RxPdoBytes* outputs) {
  take_outputs(outputs);
  const std::int64_t actual = to_counts(axis_->position(), counts_per_rad_);
  check_following_error(actual);
  const State before = state_;
  step_state_machine();
  drive_axis(actual, state_ != before);
  latch_inputs(actual);
}

void Drive::take_outputs(const RxPdoBytes* outputs) {
  if (outputs != nullptr) esm_.frame_received();
  if (!esm_.outputs_valid()) {
    // Outside Op the outputs are not used (Safe-Op keeps them in a safe state). An axis still
    // under control has lost its master: that is a fault, not a silent hold.
    outputs_valid_ = false;
    missed_frames_ = 0;
    if (controlling_) raise_fault(error_code::kCommunication);
    return;
  }
  if (outputs != nullptr) {
    outputs_ = decode(*outputs);
    outputs_valid_ = true;
    missed_frames_ = 0;
    return;
  }
  // No frame this SYNC0: the last outputs stay in force (the target is held, not extrapolated).
  if (++missed_frames_ > parameters_.max_missed_frames) {
    esm_.watchdog_expired();
    outputs_valid_ = false;
    missed_frames_ = 0;
    raise_fault(error_code::kWatchdog);
  }
}

void Drive::check_following_error(std::int64_t actual) {
  if (!controlling_) {
    following_error_counts_ = 0;
    over_window_cycles_ = 0;
    in_window_cycles_ = 0;
    return;
  }
  // Position demand minus position actual (0x60F4), the demand being the position the axis was
  // given for this instant: the one commanded last cycle.
  following_error_counts_ = to_counts(demand_rad_, counts_per_rad_) - actual;
  const std::int64_t magnitude = std::llabs(following_error_counts_);
  if (magnitude > parameters_.following_error_window_counts) {
    // "Longer than the time-out" (0x6066); a time-out of 0 faults on the first cycle over.
    if (++over_window_cycles_ > following_error_timeout_cycles_) {
      following_error_ = true;
      raise_fault(error_code::kFollowingError);
    }
  } else {
    over_window_cycles_ = 0;
  }
  // Target reached (0x6067, 0x6068): the demand stands still and the axis has stayed within the
  // position window for the window time.
  const bool in_window =
      demand_velocity_rad_s_ == 0.0 && magnitude <= parameters_.position_window_counts;
  in_window_cycles_ = in_window ? in_window_cycles_ + 1 : 0;
}

void Drive::step_state_machine() {
  if (state_ == State::kNotReadyToSwitchOn) {
    state_ = State::kSwitchOnDisabled;  // 1: initialisation (one cycle) done
    return;
  }
  Command command = Command::kNone;
  if (outputs_valid_) {
    command = decode_controlword(outputs_.controlword, last_controlword_);
    last_controlword_ = outputs_.controlword;
    // Modes of operation (0x6060): 0 asks for no change and only CSP is accepted. Any other value
    // is rejected cleanly: the display (0x6061) keeps its value and the warning bit is set.
    const std::int8_t mode = outputs_.modes_of_operation;
    mode_rejected_ = mode != kModeNone && mode != kModeCyclicSynchronousPosition;
    if (mode == kModeCyclicSynchronousPosition) mode_display_ = mode;
  }
  if (pending_fault_ != error_code::kNone) {
    // 13, from any state but the two fault states (which keep the first error code).
    if (state_ != State::kFaultReactionActive && state_ != State::kFault) {
      state_ = State::kFaultReactionActive;
      error_code_ = pending_fault_;
    }
    pending_fault_ = error_code::kNone;
    return;
  }
  // Without a valid mode there is no position loop to enable: Enable operation stops short.
  if (command == Command::kEnableOperation && mode_display_ != kModeCyclicSynchronousPosition) {
    command = Command::kSwitchOn;
  }
  const State before = state_;
  state_ = apply_command(state_, command, parameters_.quick_stop_option).next;
  if (before == State::kFault && state_ == State::kSwitchOnDisabled) {  // 15
    error_code_ = error_code::kNone;
    following_error_ = false;
  }
}

void Drive::drive_axis(std::int64_t actual, bool entered) {
  switch (state_) {
    case State::kOperationEnabled:
      if (entered) {  // 4 or 16: safe enable latches the position actual value
        latched_counts_ = actual;
        follows_target_ = false;
      }
      follow_target();
      return;
    case State::kQuickStopActive:
      if (entered) ramp_velocity_rad_s_ = demand_velocity_rad_s_;
      // Each state is reported for at least one cycle, so completion is checked from the second.
      if (!entered && ramp_velocity_rad_s_ == 0.0 &&
          parameters_.quick_stop_option == QuickStopOption::kRampThenSwitchOnDisabled) {
        state_ = State::kSwitchOnDisabled;  // 12: quick stop completed
        disable_axis();
        return;
      }
      command_axis(ramp_step(), 0.0, 0.0);
      return;
    case State::kFaultReactionActive:
      if (entered) ramp_velocity_rad_s_ = demand_velocity_rad_s_;
      if (controlling_ && parameters_.fault_reaction == FaultReaction::kQuickStopRamp) {
        if (!entered && ramp_velocity_rad_s_ == 0.0) {
          state_ = State::kFault;  // 14: fault reaction (ramp) completed
          disable_axis();
          return;
        }
        command_axis(ramp_step(), 0.0, 0.0);
        return;
      }
      if (!entered) state_ = State::kFault;  // 14: fault reaction (disable) completed
      disable_axis();
      return;
    default: disable_axis(); return;
  }
}

void Drive::follow_target() {
  // Bus positions wrap modulo 2^32: rebuild the continuous target next to where the drive is.
  const std::int64_t reference =
      follows_target_ ? to_counts(demand_rad_, counts_per_rad_) : latched_counts_;
  const std::int64_t target = unwrap_counts(outputs_.target_position, reference);
  if (!follows_target_) {
    follows_target_ = std::llabs(target - latched_counts_) <= parameters_.enable_window_counts;
  }
  if (!follows_target_) {
    command_axis(counts_to_rad(latched_counts_, counts_per_rad_), 0.0, 0.0);
    return;
  }
  const double velocity_ff =
      parameters_.use_velocity_offset ? outputs_.velocity_offset / counts_per_rad_ : 0.0;
  const double torque_ff =
      parameters_.use_torque_offset
          ? std::clamp(outputs_.torque_offset * 1e-3 * parameters_.rated_torque_nm,
                       -parameters_.max_torque_nm, parameters_.max_torque_nm)
          : 0.0;
  command_axis(counts_to_rad(target, counts_per_rad_), velocity_ff, torque_ff);
}

double Drive::ramp_step() {
  // Constant deceleration a over one cycle T: v1 = v0 - sign(v0) a T, clipped at zero, and the
  // position advances by the mean velocity (exact for the linear part of the ramp).
  const double v0 = ramp_velocity_rad_s_;
  const double dv = parameters_.quick_stop_deceleration_rad_s2 * parameters_.cycle_time_s;
  const double v1 = std::abs(v0) <= dv ? 0.0 : v0 - std::copysign(dv, v0);
  ramp_velocity_rad_s_ = v1;
  return demand_rad_ + 0.5 * (v0 + v1) * parameters_.cycle_time_s;
}

void Drive::command_axis(double position_rad, double velocity_ff_rad_s, double torque_ff_nm) {
  demand_velocity_rad_s_ =
      controlling_ ? (position_rad - demand_rad_) / parameters_.cycle_time_s : 0.0;
  demand_rad_ = position_rad;
  controlling_ = true;
  axis_->command({position_rad, velocity_ff_rad_s, torque_ff_nm, parameters_.max_torque_nm});
}

void Drive::disable_axis() {
  if (controlling_) axis_->disable();
  controlling_ = false;
  demand_velocity_rad_s_ = 0.0;
  ramp_velocity_rad_s_ = 0.0;
}

void Drive::raise_fault(std::uint16_t code) {
  if (pending_fault_ == error_code::kNone) pending_fault_ = code;  // the first cause is reported
}

void Drive::latch_inputs(std::int64_t actual) {
  namespace sw = statusword;
  std::uint16_t word = state_bits(state_);
  const bool following = state_ == State::kOperationEnabled && follows_target_;
  if (mode_rejected_ || (state_ == State::kOperationEnabled && !follows_target_)) {
    word |= sw::kWarning;
  }
  if (esm_.outputs_valid()) word |= sw::kRemote;
  const std::uint32_t reached_after = std::max<std::uint32_t>(position_window_time_cycles_, 1);
  if (controlling_ && in_window_cycles_ >= reached_after) {
    word |= sw::kTargetReached;
  }
  // The servo applies the limit; the drive sees it as the torque sitting on it.
  if (controlling_ && std::abs(axis_->torque()) >= parameters_.max_torque_nm * (1.0 - 1e-9)) {
    word |= sw::kInternalLimitActive;
  }
  if (following) word |= sw::kCspFollowsTarget;
  if (following_error_) word |= sw::kCspFollowingError;

  inputs_.statusword = word;
  inputs_.position_actual = wrap_counts(actual);
  inputs_.velocity_actual = saturate<std::int32_t>(axis_->velocity() * counts_per_rad_);
  inputs_.torque_actual =
      saturate<std::int16_t>(axis_->torque() / parameters_.rated_torque_nm * 1000.0);
  inputs_.following_error = saturate<std::int32_t>(static_cast<double>(following_error_counts_));
  inputs_.modes_of_operation_display = mode_display_;
  inputs_.error_code = error_code_;
  inputs_bytes_ = encode(inputs_);
}

}  // namespace mrtsltp::sim::ethercat
