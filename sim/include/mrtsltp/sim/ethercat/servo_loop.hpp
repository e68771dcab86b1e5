// The cascaded servo loops inside one CSP drive, run at the drive's inner rate (several steps per
// 1 ms bus cycle), free of any physics: encoder counts in, motor torque out.
//
// Per bus cycle the drive gives the loop one CycleDemand (the new CSP target and its
// feedforwards); per inner step s = 0..S-1 of the cycle the loop then
//   1. interpolates the reference for the encoder's sample instant t_k + s h: linearly from the
//      previous target (reached at this SYNC0) to the new one (reached at the next), so the
//      position demand at each SYNC0 is the target of the cycle before (the following error
//      0x60F4 compares exactly these);
//   2. estimates the velocity from the encoder counts, (counts_n - counts_{n-1}) / h;
//   3. position loop, P:           v_demand = Kp (reference - position) + k_vff v_ff;
//   4. velocity loop, PI:          tau_pi = Kv (e_v + (1 / T_i) integral e_v), e_v = v_demand - v;
//   5. total torque:               tau = tau_pi + tau_ff (J a_ff if torque feedforward is on) +
//                                  the torque offset; ONE saturation to +-torque_limit; while it
//                                  clips in the direction of e_v the integral is frozen
//                                  (conditional integration: anti-windup);
//   6. current loop, a first-order lag of bandwidth f_c on the saturated torque: the torque the
//      motor produces over the next inner step. A convex combination of bounded values, so it
//      never exceeds the limit either.
// Kv = J 2 pi f_v: the drive's load inertia setting J (what auto-tuning identifies) times the
// velocity bandwidth. All quantities are at the joint (after the gear): rad, rad/s, Nm.
#pragma once

#include <cstdint>

#include "mrtsltp/sim/ethercat/parameters.hpp"

namespace mrtsltp::sim::ethercat {

// What the drive asks of its loops for one bus cycle.
struct CycleDemand {
  double target_rad = 0.0;         // CSP target, reached at the next SYNC0
  double velocity_ff_rad_s = 0.0;  // velocity feedforward before its gain (0x60B1)
  double torque_offset_nm = 0.0;   // additive torque (0x60B2), Nm
  double torque_limit_nm = 0.0;    // |total torque| <= this (0x6072)
};

class ServoLoop {
 public:
  // Throws std::invalid_argument for invalid gains, a non-positive inertia or counts_per_rad.
  ServoLoop(const ServoGains& gains, double cycle_time_s, double inertia_kgm2,
            double counts_per_rad);

  // Power stage on at the encoder reading `counts`, at rest: the reference starts there, the
  // integral and the torque at zero.
  void start(std::int64_t counts);
  // The demand for the cycle that begins now (call before its first step()).
  void set_demand(const CycleDemand& demand);
  // One inner step at the encoder reading `counts`; returns the motor torque for the next h.
  // No allocation.
  double step(std::int64_t counts);

  int steps_per_cycle() const { return steps_per_cycle_; }
  double step_time_s() const { return step_time_s_; }
  double velocity_gain() const { return velocity_gain_; }  // Kv, Nm s/rad
  // Of the latest step: the reference it tracked (rad), the saturated torque demand (Nm), the
  // torque after the current loop (Nm), whether the saturation clipped.
  double reference_rad() const { return reference_rad_; }
  // The reference at this cycle's SYNC0 (the previous cycle's target), rad.
  double sync_reference_rad() const { return from_rad_; }
  double torque_demand_nm() const { return torque_demand_nm_; }
  double torque_nm() const { return torque_nm_; }
  bool at_torque_limit() const { return at_limit_; }

 private:
  ServoGains gains_;
  int steps_per_cycle_;
  double step_time_s_;
  double cycle_time_s_;
  double inertia_;
  double counts_per_rad_;
  double velocity_gain_;
  double current_alpha_;  // the lag's step factor 1 - exp(-2 pi f_c h)

  CycleDemand demand_;
  double from_rad_ = 0.0;             // the previous target: the reference at this SYNC0
  double slope_rad_s_ = 0.0;          // (target - from) / cycle time
  double acceleration_rad_s2_ = 0.0;  // change of the slope over the last cycle
  int step_in_cycle_ = 0;
  std::int64_t last_counts_ = 0;
  double integral_ = 0.0;  // integral of the velocity error, rad
  double reference_rad_ = 0.0;
  double torque_demand_nm_ = 0.0;
  double torque_nm_ = 0.0;
  bool at_limit_ = false;
};

}  // namespace mrtsltp::sim::ethercat
