// The parabolic transition between two adjacent segments: sections 2.2, 2.3 and 2.6 of the paper.
//
// A transition of radius L_s around the corner point q_c starts at q_ts = q_c - L_s R_i with
// velocity v_t R_i and ends at q_c + L_s R_{i+1} with velocity v_t R_{i+1}, under the constant
// acceleration vector A_t = dDR A_p (eq. 4, 22, 23), where dR = R_{i+1} - R_i, dDR = dR / ||dR||
// and A_p = min_j A_max^j / |dDR_j| (each axis's share of A_t stays within its limit).
//
// Derivation (the OCR'd text garbles eq. 6 and 10):
//   velocity: v_t R_{i+1} = v_t R_i + A_t t_m  =>  t_m = v_t ||dR|| / A_p            (eq. 5)
//   position: q(t_m) - q_ts = v_t R_i t_m + 0.5 A_t t_m^2 = 0.5 v_t t_m (R_i + R_{i+1})
//             must equal L_s (R_i + R_{i+1})        =>  t_m = 2 L_s / v_t            (eq. 6-7)
//   together: L_s = v_t^2 ||dR|| / (2 A_p)  and  v_t = sqrt(2 A_p L_s / ||dR||)      (eq. 9, 10)
// (eq. 10 in the text reads L_s = v_t ||dR|| / (2 A_p): v_t must be squared.)
//
// Facts the planner relies on:
//   - per-axis velocity along the transition is linear in t between v_t R_ij and v_t R_{i+1,j},
//     so |v_j| <= V_max^j whenever v_t <= min(V_max,i, V_max,i+1);
//   - the generalized speed is v_t at both ends and dips to v_t cos(theta/2) halfway;
//   - the point farthest from the corner is the midpoint, at distance L_s ||dR|| / 4.
#pragma once

#include <Eigen/Core>

#include "mrtsltp/planner/limits.hpp"
#include "segment.hpp"

namespace mrtsltp::planner {

struct Corner {
  double dr_norm = 0;                 // ||dR||; 0 when both segments have the same direction
  Eigen::VectorXd accel_direction;    // dDR = dR / ||dR||; zero vector when dr_norm == 0
  double accel = 0;                   // A_p, generalized acceleration of the transition
  double radius_per_speed_sq = 0;     // c = ||dR|| / (2 A_p), so that L_s = c v_t^2 (eq. 10)
  double geometric_speed_sq_cap = 0;  // largest v_t^2 allowed by the geometry (see describe_corner)
  // The legs of the geometric blend (geometric_blend.hpp), which do not depend on the speed: the
  // paper's bound L_s <= min(L_i, L_{i+1}) / 2 and the corner tolerance, l ||dR|| / 4 <= tolerance;
  // 0 when the segments are collinear.
  double leg = 0;
};

// Fills `out` (its accel_direction must already have the axes' size) for the corner between
// `in` and `out_segment`. The geometric cap on v_t^2 keeps L_s <= min(L_i, L_{i+1}) / 2
// (section 2.3, so adjacent transitions never overlap) and, when `corner_tolerance` is finite,
// keeps the corner deviation L_s ||dR|| / 4 <= corner_tolerance. Identical directions (dR = 0, the
// special case of 2.3) give c = 0 and no geometric cap: the segments join without a transition.
// `leg` is the largest radius that both bounds allow, the geometric blend's.
void describe_corner(const Segment& in, const Segment& out_segment, const AxisLimits& limits,
                     double corner_tolerance, Corner& out);

// L_s = c v_t^2 (eq. 10, corrected).
inline double transition_radius(const Corner& corner, double speed) {
  return corner.radius_per_speed_sq * speed * speed;
}

// t_m = v_t ||dR|| / A_p (eq. 5); equals 2 L_s / v_t without dividing by a speed that may be 0.
inline double transition_duration(const Corner& corner, double speed) {
  return corner.dr_norm == 0 ? 0.0 : speed * corner.dr_norm / corner.accel;
}

// Position at time tau in [0, t_m] after the transition start (eq. 23):
//   q(tau) = q_ts + v_t R_i tau + 0.5 A_t tau^2,  q_ts = q_c - L_s R_i.
void transition_position(const Eigen::Ref<const Eigen::VectorXd>& corner_point, const Segment& in,
                         const Corner& corner, double speed, double tau,
                         Eigen::Ref<Eigen::VectorXd> out);

}  // namespace mrtsltp::planner
