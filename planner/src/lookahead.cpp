#include "lookahead.hpp"

#include <algorithm>

namespace mrtsltp::planner {

// With x = w at the start corner, y = w at the end corner, D = 2 A L and
//   alpha = 1 + 2 A c_end, beta = 1 - 2 A c_end, gamma = 1 + 2 A c_start, delta = 1 - 2 A c_start,
// the accelerate and decelerate constraints of lookahead.hpp read
//   (acc)  alpha y <= delta x + D        (dec)  gamma x <= beta y + D.
// For beta > 0, (dec) is a lower bound on y; for beta <= 0 an upper bound (or none), so y = 0 is
// then the easiest end. Requiring lower bounds <= upper bounds for some y in [0, end_bound] gives
// the closed forms below.

double reverse_bound(const WindowSegment& segment, double start_c, double start_cap,
                     double end_bound) {
  const double two_a = 2 * segment.accel;
  const double d = two_a * segment.length;
  const double beta = 1 - two_a * segment.end_radius_per_speed_sq;
  const double gamma = 1 + two_a * start_c;
  const double delta = 1 - two_a * start_c;
  // (dec) with the most helpful end speed: y = end_bound when beta > 0, y = 0 otherwise.
  double bound = std::min(start_cap, (std::max(beta, 0.0) * end_bound + d) / gamma);
  const double c_sum = start_c + segment.end_radius_per_speed_sq;
  if (beta > 0 && c_sum > 0) {
    // lower bound of (dec) <= upper bound of (acc)  <=>  x (c_start + c_end) <= L  (L_c >= 0 at y =
    // x)
    bound = std::min(bound, segment.length / c_sum);
  }
  if (delta < 0) {
    // (acc) must allow y >= 0: delta x + D >= 0. Sharp start corner: its blend eats the segment.
    bound = std::min(bound, d / -delta);
  }
  return std::max(bound, 0.0);
}

double forward_bound(const WindowSegment& segment, double start_speed_sq, double start_radius,
                     double end_bound) {
  // The start corner is committed: its radius is a fixed part of the segment (c_start = 0 for the
  // remaining length).
  const double two_a = 2 * segment.accel;
  const double d = two_a * std::max(segment.length - start_radius, 0.0);
  const double alpha = 1 + two_a * segment.end_radius_per_speed_sq;
  const double beta = 1 - two_a * segment.end_radius_per_speed_sq;
  double y = std::min(end_bound, (start_speed_sq + d) / alpha);  // (acc)
  if (beta < 0) y = std::min(y, (d - start_speed_sq) / -beta);   // (dec) as an upper bound
  // (dec), the deceleration condition of eq. 14-16, as a lower bound: x <= beta y + D gives
  // y >= (x - D) / beta, binding only when x > D, i.e. after a command lowered the caps (beyond
  // rounding); otherwise case 1 of 2.5 holds ("reverse velocity planning already ensures that v_s
  // can slow down to v_t").
  // Correction (plan_fuzzer, tests/fuzz/corpus/plan/finding-*): the rounding test is on the excess
  // x - D, not on the quotient. A reverse pass that chose x to brake exactly over this segment
  // leaves x - D at rounding level, and where 2 A c_end is 1 within rounding (beta ~ 0, e.g.
  // per-axis limits that make A_i and A_p match the corner) the quotient is an arbitrary speed
  // (1/64 in the finding): the end speed then exceeded the corner's geometric cap, its blend ate
  // more than the segment and the samples jumped (311 rad/s^2 against A_max = 4).
  // The allowance is relative to the motion left, x + D. An excess of absolute rounding (a
  // fraction of an ulp of the segment's length, from a re-plan at an offset late in braking to
  // rest) exceeds it at low speed, and dropping that one instead would stretch the braking rate:
  // realtime.cpp does not make that re-plan (forced_to_rest says why).
  const double rounding = 1e-12 * (start_speed_sq + d);
  const double excess = start_speed_sq - d;
  const double lowest = beta > 0 && excess > rounding ? excess / beta : 0.0;
  return std::max(lowest > y + rounding ? lowest : y, 0.0);
}

void reverse_pass(const WindowSegment* segments, int count, double* bounds) {
  if (count <= 0) return;
  bounds[count - 1] = 0;  // at rest at the window's end (2.4: "the final velocity ... is zero")
  for (int j = count - 1; j >= 1; --j) {
    const WindowSegment& before = segments[j - 1];
    bounds[j - 1] = reverse_bound(segments[j], before.end_radius_per_speed_sq,
                                  before.end_speed_sq_cap, bounds[j]);
  }
}

void plan_window(const WindowSegment* segments, int count, double start_speed_sq,
                 double start_radius, double* corner_speed_sq) {
  reverse_pass(segments, count, corner_speed_sq);
  double w = start_speed_sq;
  double radius = start_radius;
  for (int j = 0; j < count; ++j) {
    w = forward_bound(segments[j], w, radius, corner_speed_sq[j]);
    corner_speed_sq[j] = w;
    radius = segments[j].end_radius_per_speed_sq * w;
  }
}

}  // namespace mrtsltp::planner
