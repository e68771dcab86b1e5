#include "mrtsltp/planner/straight_profile.hpp"

#include <algorithm>
#include <cmath>

namespace mrtsltp {

namespace {
// Time to change speed from v0 to v1 over distance d at constant rate: d / mean speed (robust
// when v1 - v0 is tiny, unlike (v1 - v0) / A).
double phase_time(double distance, double v0, double v1) {
  const double mean_twice = v0 + v1;
  return mean_twice > 0 ? 2 * distance / mean_twice : 0.0;
}
}  // namespace

StraightProfile plan_straight(double length, double start_speed_sq, double end_speed_sq,
                              double speed_cap, double accel) {
  StraightProfile p;
  p.length = std::max(length, 0.0);
  // Critical velocity, eq. 14/15, capped by the feed (Fig. 4, second case).
  const double critical_sq = 0.5 * (start_speed_sq + end_speed_sq + 2 * accel * p.length);
  double peak_sq = std::min(critical_sq, speed_cap * speed_cap);
  double accel_distance = 0, decel_distance = 0, cruise_distance = 0;
  p.accel = p.decel = accel;
  if (peak_sq >= std::max(start_speed_sq, end_speed_sq)) {
    accel_distance = (peak_sq - start_speed_sq) / (2 * accel);
    decel_distance = (peak_sq - end_speed_sq) / (2 * accel);
    // Zero up to rounding when the peak is the critical velocity (a triangle).
    cruise_distance = std::max(p.length - accel_distance - decel_distance, 0.0);
  } else {
    // Only reachable by rounding (the look-ahead keeps |w1 - w0| <= 2 A L): a single phase over the
    // whole length, whose rate then exceeds A by a few ulps.
    peak_sq = std::max(start_speed_sq, end_speed_sq);
    (start_speed_sq < end_speed_sq ? accel_distance : decel_distance) = p.length;
    const double rate = p.length > 0 ? std::abs(end_speed_sq - start_speed_sq) / (2 * p.length) : 0.0;
    (start_speed_sq < end_speed_sq ? p.accel : p.decel) = rate;
  }
  p.start_speed = std::sqrt(start_speed_sq);
  p.peak_speed = std::sqrt(peak_sq);
  p.end_speed = std::sqrt(end_speed_sq);
  p.accel_time = phase_time(accel_distance, p.start_speed, p.peak_speed);
  p.decel_time = phase_time(decel_distance, p.peak_speed, p.end_speed);
  p.cruise_time = p.peak_speed > 0 ? cruise_distance / p.peak_speed : 0.0;
  return p;
}

double StraightProfile::distance_at(double t) const {
  if (t <= 0) return 0;
  if (t < accel_time) return start_speed * t + 0.5 * accel * t * t;
  const double accel_distance = 0.5 * (start_speed + peak_speed) * accel_time;
  t -= accel_time;
  if (t < cruise_time) return accel_distance + peak_speed * t;
  const double before_decel = accel_distance + peak_speed * cruise_time;
  t = std::min(t - cruise_time, decel_time);
  return std::min(before_decel + peak_speed * t - 0.5 * decel * t * t, length);
}

double StraightProfile::speed_at(double t) const {
  if (t <= 0) return start_speed;
  if (t < accel_time) return start_speed + accel * t;
  t -= accel_time;
  if (t < cruise_time) return peak_speed;
  t = std::min(t - cruise_time, decel_time);
  return peak_speed - decel * t;
}

}  // namespace mrtsltp
