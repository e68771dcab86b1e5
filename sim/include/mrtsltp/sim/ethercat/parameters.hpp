// Parameters of the emulated drives and bus: one documented default set, used by every scenario.
// Each drive field names the CiA 402 object (IEC 61800-7-201 / CiA 402-2) it stands for. Positions
// in the drive are encoder counts (motor side); everything else is SI at the joint (after the gear)
// unless the name says otherwise. See docs/ethercat.md for the reasoning behind each default.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrtsltp::sim::ethercat {

// Quick stop option code (0x605A). Only the quick-stop-ramp variants are emulated; 1, 3, 4 (slow
// down ramp, current or voltage limit) and 5, 7, 8 have no counterpart in a position-servo model.
enum class QuickStopOption : std::int16_t {
  kRampThenSwitchOnDisabled = 2,  // decelerate on 0x6085, then transition 12 to Switch on disabled
  kRampAndStay = 6,               // decelerate on 0x6085, stay in Quick stop active (16 allowed)
};

// Fault reaction option code (0x605E).
enum class FaultReaction : std::int16_t {
  kDisableDrive = 0,   // power stage off at once: the axis coasts or its brake holds it
  kQuickStopRamp = 2,  // decelerate on the quick stop ramp (0x6085), then power stage off
};

// The drive's servo loops (servo_loop.hpp), the same for every axis: bandwidths, which the drive
// turns into gains with each axis's load inertia. Defaults and their sources: docs/ethercat.md,
// "Servo loops".
struct ServoGains {
  // Inner rate of the position and velocity loops and of the encoder sampling, Hz: a whole
  // multiple of the bus cycle. 2 kHz: the errors are within 5 % of 8 kHz (docs/simulation.md).
  double loop_rate_hz = 2000.0;
  double position_gain_1_s = 125.0;         // Kp, (rad/s) per rad: about 2 pi f_v / 5
  double velocity_bandwidth_hz = 100.0;     // f_v: Kv = J 2 pi f_v
  double velocity_integral_time_s = 0.016;  // T_i: the integral corner at f_v / 10
  double current_bandwidth_hz = 1000.0;     // f_c of the current (torque) loop's first-order lag
  double velocity_feedforward_gain = 0.9;   // k_vff, on the velocity offset 0x60B1 (0..1)
  bool torque_feedforward = true;           // J times the demand's acceleration, added to torque
};

struct DriveParameters {
  double cycle_time_s = 0.001;  // SYNC0 period the drive runs on: the bus cycle, s

  // Position factor (0x608F encoder increments, 0x6091 gear ratio).
  std::uint32_t encoder_bits = 20;  // counts per motor revolution = 2^encoder_bits (1..31)
  double gear_ratio = 100.0;        // motor revolutions per joint revolution
  // => 2^20 * 100 / (2 pi) = 16.69e6 counts per joint rad; i32 spans +-128.7 rad (+-20.5 turns).

  // Torque (0x6076 rated torque, 0x6072 max torque), referred to the joint.
  double rated_torque_nm = 100.0;  // Nm; the 1000 per mille of the torque PDOs
  double max_torque_nm = 300.0;    // Nm; the servo's torque is limited to +-this (bit 11 when hit)

  // Following error (0x6065 window, 0x6066 time-out): fault 0x8611 when |demand - actual| has been
  // above the window for longer than the time-out.
  std::uint32_t following_error_window_counts = 1u << 20;  // 1 motor revolution = 62.8 mrad joint
  std::uint32_t following_error_timeout_ms = 10;

  // Target reached, statusword bit 10 (0x6067 position window, 0x6068 position window time).
  std::uint32_t position_window_counts = 10000;  // 0.6 mrad at the joint
  std::uint32_t position_window_time_ms = 10;

  // Quick stop and fault reaction (0x6085 quick stop deceleration, 0x605A, 0x605E).
  double quick_stop_deceleration_rad_s2 = 20.0;  // rad/s^2 at the joint
  QuickStopOption quick_stop_option = QuickStopOption::kRampThenSwitchOnDisabled;
  FaultReaction fault_reaction = FaultReaction::kQuickStopRamp;

  // Safe enable (manufacturer specific): after the transition to Operation enabled the drive holds
  // the position it latched and ignores targets farther than this from it (statusword bit 12 = 0),
  // until one is within it; from then on it follows every target.
  std::uint32_t enable_window_counts = 16384;  // 1/64 motor revolution = 0.98 mrad at the joint

  // Watchdog (cf. SM watchdog, 0x10F1 sync error limit): in Op, the drive tolerates this many
  // consecutive cycles without a frame; the next one faults it (0x8130) and drops the ESM to
  // Safe-Op with AL status code 0x001B.
  std::uint32_t max_missed_frames = 3;

  // Feedforward from the RxPDO (0x60B1 velocity offset, 0x60B2 torque offset). When off, the
  // offsets are ignored and the servo gets zero feedforward.
  bool use_velocity_offset = true;
  bool use_torque_offset = true;

  ServoGains servo;
};

struct BusParameters {
  // Transport delay in whole cycles, per direction. 1 and 1 model a DC-synchronised master: the
  // outputs of task cycle k take effect at the next SYNC0, the inputs it reads were latched at the
  // previous one.
  std::uint32_t output_delay_cycles = 1;  // master -> drives (RxPDO), cycles (0..1000)
  std::uint32_t input_delay_cycles = 1;   // drives -> master (TxPDO), cycles (0..1000)
  // Per frame, the probability that it reaches the drives one cycle late (after their SYNC0).
  double jitter_probability = 0.0;
  // Per frame, the probability that it is lost (neither direction is delivered).
  double loss_probability = 0.0;
  // Frames sent in these master cycles are lost / late, in addition to the random ones.
  std::vector<std::uint64_t> lost_cycles;
  std::vector<std::uint64_t> late_cycles;
  std::uint64_t seed = 1;  // seeds jitter and loss: the same seed gives the same run
};

// The first field out of range: its name, the range it must be in ("must be at most 100
// (loop_rate_hz / 20)") and its value; what() is "ethercat: FIELD REQUIREMENT, got VALUE". A caller
// that knows where the value came from (the scenario loader) reports the requirement there.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string field, std::string requirement, double value);
  const std::string& field() const { return field_; }
  const std::string& requirement() const { return requirement_; }
  double value() const { return value_; }

 private:
  std::string field_, requirement_;
  double value_;
};

// Throw ParameterError for the first field out of range. Called by the constructors.
void validate(const DriveParameters& parameters);  // servo included
void validate(const ServoGains& gains, double cycle_time_s);
void validate(const BusParameters& parameters);

}  // namespace mrtsltp::sim::ethercat
