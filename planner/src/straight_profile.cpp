#include "straight_profile.hpp"

#include <algorithm>
#include <cmath>

namespace mrtsltp::planner {

namespace {
// Time to change speed from v0 to v1 over distance d at constant rate: d / mean speed (robust
// when v1 - v0 is tiny, unlike (v1 - v0) / A).
double phase_time(double distance, double v0, double v1) {
  const double mean_twice = v0 + v1;
  return mean_twice > 0 ? 2 * distance / mean_twice : 0.0;
}

// Fills the profile from its three distances and the cruise speed^2.
void finish(StraightProfile& p, double start_sq, double cruise_sq, double end_sq,
            double first_distance, double cruise_distance, double last_distance) {
  p.start_speed = std::sqrt(start_sq);
  p.cruise_speed = std::sqrt(cruise_sq);
  p.end_speed = std::sqrt(end_sq);
  p.first_time = phase_time(first_distance, p.start_speed, p.cruise_speed);
  p.cruise_time = p.cruise_speed > 0 ? cruise_distance / p.cruise_speed : 0.0;
  p.last_time = phase_time(last_distance, p.cruise_speed, p.end_speed);
}

// One phase over the whole length from start_sq to end_sq: what is left when the length is only
// just enough (by rounding, or a stop that cannot finish in this segment).
StraightProfile single_phase(double length, double start_sq, double end_sq) {
  StraightProfile p;
  p.length = length;
  p.first_rate = length > 0 ? (end_sq - start_sq) / (2 * length) : 0.0;
  finish(p, start_sq, end_sq, end_sq, length, 0, 0);
  return p;
}
}  // namespace

StraightProfile plan_straight(double length, double start_speed_sq, double end_speed_sq,
                              double speed_cap, double accel) {
  length = std::max(length, 0.0);
  const double cap_sq = speed_cap * speed_cap;
  if (start_speed_sq > cap_sq) {
    // Slow down at once to the cap (or to v_t if the corner must be taken faster).
    const double cruise_sq = std::max(cap_sq, end_speed_sq);
    const double first = (start_speed_sq - cruise_sq) / (2 * accel);
    const double last = (cruise_sq - end_speed_sq) / (2 * accel);
    if (cruise_sq == 0 && first <= length) {
      // A stop within this segment: the profile ends at rest after v^2 / (2 A).
      StraightProfile p;
      p.length = first;
      p.first_rate = -accel;
      finish(p, start_speed_sq, 0, 0, first, 0, 0);
      return p;
    }
    if (first + last > length) return single_phase(length, start_speed_sq, end_speed_sq);
    StraightProfile p;
    p.length = length;
    p.first_rate = -accel;
    p.last_rate = -accel;
    finish(p, start_speed_sq, cruise_sq, end_speed_sq, first, length - first - last, last);
    return p;
  }
  // Critical velocity, eq. 14/15, capped by the feed (Fig. 4, second case).
  const double critical_sq = 0.5 * (start_speed_sq + end_speed_sq + 2 * accel * length);
  const double peak_sq = std::min(critical_sq, cap_sq);
  // Below max(v_s, v_t) only by rounding (the look-ahead keeps |w1 - w0| <= 2 A L).
  if (peak_sq < std::max(start_speed_sq, end_speed_sq))
    return single_phase(length, start_speed_sq, end_speed_sq);
  const double first = (peak_sq - start_speed_sq) / (2 * accel);
  const double last = (peak_sq - end_speed_sq) / (2 * accel);
  StraightProfile p;
  p.length = length;
  p.first_rate = accel;
  p.last_rate = -accel;
  // The cruise is zero up to rounding when the peak is the critical velocity (a triangle).
  finish(p, start_speed_sq, peak_sq, end_speed_sq, first, std::max(length - first - last, 0.0),
         last);
  return p;
}

double StraightProfile::distance_at(double t) const {
  if (t <= 0) return 0;
  if (t < first_time) return start_speed * t + 0.5 * first_rate * t * t;
  const double first_distance = 0.5 * (start_speed + cruise_speed) * first_time;
  t -= first_time;
  if (t < cruise_time) return first_distance + cruise_speed * t;
  const double before_last = first_distance + cruise_speed * cruise_time;
  t = std::min(t - cruise_time, last_time);
  return std::min(before_last + cruise_speed * t + 0.5 * last_rate * t * t, length);
}

double StraightProfile::speed_at(double t) const {
  if (t <= 0) return start_speed;
  if (t < first_time) return start_speed + first_rate * t;
  t -= first_time;
  if (t < cruise_time) return cruise_speed;
  t = std::min(t - cruise_time, last_time);
  return std::max(cruise_speed + last_rate * t, 0.0);
}

bool StraightProfile::brakes_to_rest_from(double t) const {
  if (end_speed != 0) return false;
  if (last_time > 0) return last_rate < 0 && t >= first_time + cruise_time;
  return cruise_time == 0 && first_rate < 0;
}

}  // namespace mrtsltp::planner
