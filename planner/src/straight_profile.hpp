// The velocity profile of the straight part of a segment, between the end of the previous
// transition (speed v_s) and the start of the next (speed v_t): section 2.5 of the paper.
//
// The paper's cases (Figs. 4-7) are all one trapezoid: accelerate at A_max,i from v_s to the
// critical velocity v_c = sqrt((v_s^2 + v_t^2 + 2 A_max L_c) / 2) (eq. 14, 15), capped at the feed
// V_F (then cruise at V_F), and decelerate to v_t; a phase of zero length is simply absent.
// After a feed override decrease or a stop command (3.1, 3.2) the start can be faster than the
// cap: then the first phase decelerates at once to the cap. A cap of 0 with v_t = 0 (a stop) ends
// the profile where the speed reaches 0, usually before the segment's end.
// Every phase runs along the segment's direction at no more than A_max,i, so each axis sees
// |a R_ij| <= A_max^j (eq. 3).
#pragma once

namespace mrtsltp::planner {

struct StraightProfile {
  double length = 0;        // distance covered, L_c (or the stopping distance, see above)
  double start_speed = 0;   // v_s
  double cruise_speed = 0;  // v_c or V_F
  double end_speed = 0;     // v_t
  double first_rate = 0;    // signed rate of the first phase (v_s -> cruise), > 0 accelerates
  double last_rate = 0;     // signed rate of the last phase (cruise -> v_t)
  double first_time = 0;
  double cruise_time = 0;
  double last_time = 0;

  double duration() const { return first_time + cruise_time + last_time; }
  // Distance travelled after time t (t clamped to [0, duration()]).
  double distance_at(double t) const;
  // Generalized speed at time t (t clamped to [0, duration()]).
  double speed_at(double t) const;
  // From time t to its end the profile brakes to rest in one phase. That phase's rate is A_max,i
  // or, stretched by rounding, just above it: plan_straight brakes to rest only at -accel, or in
  // single_phase when the length is too short for that (so its rate is at least accel).
  bool brakes_to_rest_from(double t) const;
};

// The time-optimal profile over `length` from start_speed_sq to end_speed_sq under `accel` and
// the speed cap. The look-ahead guarantees |end^2 - start^2| <= 2 accel length; when rounding makes
// it fail by a few ulps, the phase's rate is stretched to fit exactly (never the distance).
StraightProfile plan_straight(double length, double start_speed_sq, double end_speed_sq,
                              double speed_cap, double accel);

}  // namespace mrtsltp::planner
