// Speed profiles along a task-space path (the paper's section 4.3 moves the end of tool "along the
// arc path with a S-type velocity profile in the task space"). Every profile is a chain of phases
// of constant jerk, so one evaluator serves the constant, trapezoidal and S-type shapes.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mrtsltp/robot/path.hpp"

namespace mrtsltp::robot {
namespace {

void require_positive(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("speed profile: ") + what +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

}  // namespace

SpeedProfile::SpeedProfile(double length, double v0, double peak_v, double peak_a,
                           const std::vector<Spec>& specs)
    : length_(length), peak_v_(peak_v), peak_a_(peak_a) {
  double t = 0.0;
  double s = 0.0;
  double v = v0;
  for (const Spec& spec : specs) {
    if (spec.duration <= 0.0) continue;  // a phase the limits made vanish
    phases_.push_back({t, spec.duration, s, v, spec.a0, spec.jerk});
    const double d = spec.duration;
    s += v * d + spec.a0 * d * d / 2.0 + spec.jerk * d * d * d / 6.0;
    v += spec.a0 * d + spec.jerk * d * d / 2.0;
    t += d;
  }
  duration_ = t;
}

SpeedProfile SpeedProfile::constant(double length_mm, double speed_mm_s) {
  require_positive(length_mm, "length");
  require_positive(speed_mm_s, "speed");
  return SpeedProfile(length_mm, speed_mm_s, speed_mm_s, 0.0, {{length_mm / speed_mm_s, 0.0, 0.0}});
}

SpeedProfile SpeedProfile::trapezoidal(double length_mm, double v_max, double a_max) {
  require_positive(length_mm, "length");
  require_positive(v_max, "v_max");
  require_positive(a_max, "a_max");
  // Accelerating to v and braking from it covers v^2 / a; a short path never reaches v_max.
  const double v = std::min(v_max, std::sqrt(a_max * length_mm));
  const double ta = v / a_max;
  const double tv = (length_mm - v * v / a_max) / v;
  return SpeedProfile(length_mm, 0.0, v, a_max,
                      {{ta, a_max, 0.0}, {tv, 0.0, 0.0}, {ta, -a_max, 0.0}});
}

SpeedProfile SpeedProfile::s_type(double length_mm, double v_max, double a_max, double j_max) {
  require_positive(length_mm, "length");
  require_positive(v_max, "v_max");
  require_positive(a_max, "a_max");
  require_positive(j_max, "j_max");
  // Reaching speed v from rest takes T_a = T_j + v / a_p with jerk phases T_j = a_p / j, where
  // a_p = a_max if v >= a_max^2 / j_max, else a_p = sqrt(v j_max) and T_a = 2 T_j; by symmetry the
  // acceleration covers v T_a / 2 and so does the braking.
  const double v_corner = a_max * a_max / j_max;  // slowest speed at which a_max is reached
  const auto accel_time = [&](double v) {
    return v >= v_corner ? a_max / j_max + v / a_max : 2.0 * std::sqrt(v / j_max);
  };
  double v = v_max;
  if (v * accel_time(v) > length_mm) {
    // No cruise: the largest v with v T_a(v) = L. With a_max reached, v^2 + v a^2/j - a L = 0;
    // without, 2 v^1.5 / sqrt(j) = L.
    const double with_a =
        (-v_corner + std::sqrt(v_corner * v_corner + 4.0 * a_max * length_mm)) / 2.0;
    v = with_a >= v_corner ? with_a : std::pow(length_mm * std::sqrt(j_max) / 2.0, 2.0 / 3.0);
  }
  const double a_p = v >= v_corner ? a_max : std::sqrt(v * j_max);
  const double tj = a_p / j_max;
  const double tc = accel_time(v) - 2.0 * tj;
  const double tv = std::max(0.0, (length_mm - v * accel_time(v)) / v);
  return SpeedProfile(length_mm, 0.0, v, a_p,
                      {{tj, 0.0, j_max},
                       {tc, a_p, 0.0},
                       {tj, a_p, -j_max},
                       {tv, 0.0, 0.0},
                       {tj, 0.0, -j_max},
                       {tc, -a_p, 0.0},
                       {tj, -a_p, j_max}});
}

SpeedProfile SpeedProfile::s_type_with_duration(double length_mm, double duration_s,
                                                double accel_fraction, double jerk_fraction) {
  require_positive(length_mm, "length");
  require_positive(duration_s, "duration");
  if (!(accel_fraction > 0.0 && accel_fraction <= 0.5 && jerk_fraction > 0.0 &&
        jerk_fraction <= 0.5)) {
    throw std::invalid_argument(
        "speed profile: need 0 < accel_fraction <= 0.5 and 0 < jerk_fraction <= 0.5");
  }
  const double ta = accel_fraction * duration_s;
  const double tj = jerk_fraction * ta;
  // Distance = v (T - T_a) (acceleration and braking each cover v T_a / 2); the speed gained while
  // accelerating is a_p (T_a - T_j); the jerk builds a_p in T_j.
  const double v = length_mm / (duration_s - ta);
  const double a_p = v / (ta - tj);
  const double j = a_p / tj;
  const double tc = ta - 2.0 * tj;
  return SpeedProfile(length_mm, 0.0, v, a_p,
                      {{tj, 0.0, j},
                       {tc, a_p, 0.0},
                       {tj, a_p, -j},
                       {duration_s - 2.0 * ta, 0.0, 0.0},
                       {tj, 0.0, -j},
                       {tc, -a_p, 0.0},
                       {tj, -a_p, j}});
}

const SpeedProfile::Phase& SpeedProfile::phase_at(double t) const {
  std::size_t k = 0;
  while (k + 1 < phases_.size() && t >= phases_[k + 1].t0) ++k;
  return phases_[k];
}

double SpeedProfile::position(double t) const {
  if (t >= duration_) return length_;  // exactly the end, without the phases' rounding
  if (t <= 0.0) return 0.0;
  const Phase& p = phase_at(t);
  const double d = t - p.t0;
  const double s = p.s0 + p.v0 * d + p.a0 * d * d / 2.0 + p.jerk * d * d * d / 6.0;
  return std::clamp(s, 0.0, length_);
}

double SpeedProfile::velocity(double t) const {
  const Phase& p = phase_at(std::clamp(t, 0.0, duration_));
  const double d = std::clamp(t, 0.0, duration_) - p.t0;
  return p.v0 + p.a0 * d + p.jerk * d * d / 2.0;
}

double SpeedProfile::acceleration(double t) const {
  const Phase& p = phase_at(std::clamp(t, 0.0, duration_));
  const double d = std::clamp(t, 0.0, duration_) - p.t0;
  return p.a0 + p.jerk * d;
}

}  // namespace mrtsltp::robot
