// The drive's cascaded loops (see servo_loop.hpp for the order of one inner step).
#include "mrtsltp/sim/ethercat/servo_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mrtsltp/sim/ethercat/counts.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

constexpr double kPi = 3.14159265358979323846;

double checked_positive(double x, const char* what) {
  if (!(std::isfinite(x) && x > 0.0))
    throw std::invalid_argument(std::string("ServoLoop: ") + what + " must be positive");
  return x;
}

}  // namespace

ServoLoop::ServoLoop(const ServoGains& gains, double cycle_time_s, double inertia_kgm2,
                     double counts_per_rad)
    : gains_((validate(gains, cycle_time_s), gains)),
      steps_per_cycle_(static_cast<int>(std::lround(gains.loop_rate_hz * cycle_time_s))),
      step_time_s_(cycle_time_s / steps_per_cycle_),
      cycle_time_s_(cycle_time_s),
      inertia_(checked_positive(inertia_kgm2, "inertia_kgm2")),
      counts_per_rad_(checked_positive(counts_per_rad, "counts_per_rad")),
      velocity_gain_(inertia_ * 2 * kPi * gains.velocity_bandwidth_hz),
      // Exact discretisation of the lag tau' = 2 pi f_c (tau_demand - tau) over one step.
      current_alpha_(1.0 - std::exp(-2 * kPi * gains.current_bandwidth_hz * step_time_s_)) {}

void ServoLoop::start(std::int64_t counts) {
  const double position = counts_to_rad(counts, counts_per_rad_);
  demand_ = CycleDemand{position, 0.0, 0.0, demand_.torque_limit_nm};
  from_rad_ = position;
  slope_rad_s_ = 0.0;
  acceleration_rad_s2_ = 0.0;
  step_in_cycle_ = 0;
  last_counts_ = counts;
  integral_ = 0.0;
  reference_rad_ = position;
  torque_demand_nm_ = 0.0;
  torque_nm_ = 0.0;
  at_limit_ = false;
}

void ServoLoop::set_demand(const CycleDemand& demand) {
  from_rad_ = demand_.target_rad;  // the previous target is where this cycle's reference starts
  const double slope = (demand.target_rad - from_rad_) / cycle_time_s_;
  acceleration_rad_s2_ = (slope - slope_rad_s_) / cycle_time_s_;
  slope_rad_s_ = slope;
  demand_ = demand;
  step_in_cycle_ = 0;
}

double ServoLoop::step(std::int64_t counts) {
  const double h = step_time_s_;
  // 1. The reference at this sample instant; held at the target if the next demand is late.
  const int s = std::min(step_in_cycle_, steps_per_cycle_);
  reference_rad_ = from_rad_ + slope_rad_s_ * (s * h);
  ++step_in_cycle_;
  // 2. Velocity from the encoder counts of consecutive samples.
  const double position = counts_to_rad(counts, counts_per_rad_);
  const double velocity = static_cast<double>(counts - last_counts_) / counts_per_rad_ / h;
  last_counts_ = counts;
  // 3. Position loop.
  const double velocity_demand = gains_.position_gain_1_s * (reference_rad_ - position) +
                                 gains_.velocity_feedforward_gain * demand_.velocity_ff_rad_s;
  // 4.-5. Velocity PI, feedforwards, the one saturation with conditional integration.
  const double error = velocity_demand - velocity;
  const double feedforward = (gains_.torque_feedforward ? inertia_ * acceleration_rad_s2_ : 0.0) +
                             demand_.torque_offset_nm;
  const double limit = demand_.torque_limit_nm;
  const auto total = [&](double integral) {
    return velocity_gain_ * (error + integral / gains_.velocity_integral_time_s) + feedforward;
  };
  const double integrated = integral_ + error * h;
  double torque = total(integrated);
  if (std::abs(torque) > limit && torque * error > 0.0) {
    torque = total(integral_);  // saturated and the error drives further into it: freeze
  } else {
    integral_ = integrated;
  }
  at_limit_ = std::abs(torque) >= limit;
  torque_demand_nm_ = std::clamp(torque, -limit, limit);
  // 6. Current loop.
  torque_nm_ += current_alpha_ * (torque_demand_nm_ - torque_nm_);
  return torque_nm_;
}

}  // namespace mrtsltp::sim::ethercat
