// Range checks of the drive and bus parameters, run once by the constructors (never in a cycle).
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrtsltp/sim/ethercat/parameters.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

// The shortest text that reads back as the same double, so that a bound such as 2 pi f_v never
// reads equal to a value just beyond it; without an exponent where that stays short ("100000").
std::string number(double x) {
  char text[32];
  const bool plain = x == 0 || (std::abs(x) >= 1e-6 && std::abs(x) < 1e15);
  const auto result = plain ? std::to_chars(text, text + sizeof text, x, std::chars_format::fixed)
                            : std::to_chars(text, text + sizeof text, x);
  return std::string(text, result.ptr);
}

std::string at_most(double bound) { return "must be at most " + number(bound); }
std::string between(double low, double high) {
  return "must be between " + number(low) + " and " + number(high);
}
const char* const kPositive = "must be > 0";

void require(bool ok, const char* field, const std::string& requirement, double value) {
  if (!ok) throw ParameterError(field, requirement, value);
}

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

constexpr std::uint32_t kMaxI32 =
    static_cast<std::uint32_t>(std::numeric_limits<std::int32_t>::max());
constexpr std::uint32_t kMaxDelayCycles = 1000;
// 100 kHz: beyond any servo drive's loop rate, and 100 physics steps per bus cycle.
constexpr double kMaxLoopRate = 100'000.0;
constexpr double kPi = 3.14159265358979323846;

}  // namespace

ParameterError::ParameterError(std::string field, std::string requirement, double value)
    : std::invalid_argument("ethercat: " + field + " " + requirement + ", got " + number(value)),
      field_(std::move(field)),
      requirement_(std::move(requirement)),
      value_(value) {}

void validate(const DriveParameters& p) {
  require(positive(p.cycle_time_s), "cycle_time_s", kPositive, p.cycle_time_s);
  require(p.encoder_bits >= 1 && p.encoder_bits <= 31, "encoder_bits", between(1, 31),
          p.encoder_bits);
  require(positive(p.gear_ratio), "gear_ratio", kPositive, p.gear_ratio);
  require(positive(p.rated_torque_nm), "rated_torque_nm", kPositive, p.rated_torque_nm);
  require(positive(p.max_torque_nm), "max_torque_nm", kPositive, p.max_torque_nm);
  require(p.following_error_window_counts <= kMaxI32, "following_error_window_counts",
          at_most(kMaxI32), p.following_error_window_counts);
  require(p.position_window_counts <= kMaxI32, "position_window_counts", at_most(kMaxI32),
          p.position_window_counts);
  require(positive(p.quick_stop_deceleration_rad_s2), "quick_stop_deceleration_rad_s2", kPositive,
          p.quick_stop_deceleration_rad_s2);
  require(p.quick_stop_option == QuickStopOption::kRampThenSwitchOnDisabled ||
              p.quick_stop_option == QuickStopOption::kRampAndStay,
          "quick_stop_option", "must be 2 or 6 (a quick stop ramp)",
          static_cast<double>(p.quick_stop_option));
  require(p.fault_reaction == FaultReaction::kDisableDrive ||
              p.fault_reaction == FaultReaction::kQuickStopRamp,
          "fault_reaction", "must be 0 or 2", static_cast<double>(p.fault_reaction));
  require(p.enable_window_counts <= kMaxI32, "enable_window_counts", at_most(kMaxI32),
          p.enable_window_counts);
  validate(p.servo, p.cycle_time_s);
}

void validate(const ServoGains& g, double cycle_time_s) {
  require(positive(g.loop_rate_hz) && g.loop_rate_hz <= kMaxLoopRate, "loop_rate_hz",
          "must be > 0 and at most " + number(kMaxLoopRate), g.loop_rate_hz);
  // The inner steps tile the bus cycle exactly: the reference is interpolated per step.
  const double steps = g.loop_rate_hz * cycle_time_s;
  require(steps >= 1.0 && std::abs(steps - std::round(steps)) <= 1e-9 * steps, "loop_rate_hz",
          "must be a whole multiple of the bus cycle's rate (" + number(1 / cycle_time_s) + " Hz)",
          g.loop_rate_hz);
  require(positive(g.position_gain_1_s), "position_gain_1_s", kPositive, g.position_gain_1_s);
  // A sampled loop with about one and a half steps of delay (velocity estimate, torque hold) and
  // the current lag loses its phase margin well before the Nyquist frequency: at rate / 10 the
  // loaded arm already rings without settling (docs/simulation.md); at most rate / 20.
  require(positive(g.velocity_bandwidth_hz) && g.velocity_bandwidth_hz <= g.loop_rate_hz / 20,
          "velocity_bandwidth_hz",
          "must be > 0 and at most " + number(g.loop_rate_hz / 20) + " (loop_rate_hz / 20)",
          g.velocity_bandwidth_hz);
  // The position loop must be slower than the velocity loop it commands.
  require(g.position_gain_1_s <= 2 * kPi * g.velocity_bandwidth_hz, "position_gain_1_s",
          at_most(2 * kPi * g.velocity_bandwidth_hz) + " (2 pi velocity_bandwidth_hz)",
          g.position_gain_1_s);
  require(positive(g.velocity_integral_time_s), "velocity_integral_time_s", kPositive,
          g.velocity_integral_time_s);
  require(positive(g.current_bandwidth_hz), "current_bandwidth_hz", kPositive,
          g.current_bandwidth_hz);
  require(std::isfinite(g.velocity_feedforward_gain) && g.velocity_feedforward_gain >= 0.0 &&
              g.velocity_feedforward_gain <= 1.0,
          "velocity_feedforward_gain", between(0, 1), g.velocity_feedforward_gain);
}

void validate(const BusParameters& p) {
  require(p.output_delay_cycles <= kMaxDelayCycles, "output_delay_cycles", at_most(kMaxDelayCycles),
          p.output_delay_cycles);
  require(p.input_delay_cycles <= kMaxDelayCycles, "input_delay_cycles", at_most(kMaxDelayCycles),
          p.input_delay_cycles);
  require(p.jitter_probability >= 0.0 && p.jitter_probability <= 1.0, "jitter_probability",
          between(0, 1), p.jitter_probability);
  require(p.loss_probability >= 0.0 && p.loss_probability <= 1.0, "loss_probability", between(0, 1),
          p.loss_probability);
}

}  // namespace mrtsltp::sim::ethercat
