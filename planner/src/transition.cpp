#include "transition.hpp"

#include <cmath>
#include <limits>

namespace mrtsltp::planner {

namespace {
constexpr double kCollinear = 1e-12;  // ||dR|| of directions that differ by rounding alone
}  // namespace

void describe_corner(const Segment& in, const Segment& out_segment, const AxisLimits& limits,
                     double corner_tolerance, Corner& out) {
  out.accel_direction = out_segment.direction - in.direction;  // dR
  out.dr_norm = out.accel_direction.norm();
  if (out.dr_norm == 0) {
    // Special situation of 2.3: same direction cosines, no transition zone, L_s = 0.
    out.accel_direction.setZero();
    out.accel = std::numeric_limits<double>::infinity();
    out.radius_per_speed_sq = 0;
    out.geometric_speed_sq_cap = std::numeric_limits<double>::infinity();
    out.leg = 0;
    return;
  }
  out.accel_direction /= out.dr_norm;                                              // dDR
  out.accel = largest_scale_within(out.accel_direction, limits.max_acceleration);  // A_p
  out.radius_per_speed_sq = out.dr_norm / (2 * out.accel);
  // L_s <= min(L_i, L_{i+1}) / 2  <=>  v_t^2 <= min(L_i, L_{i+1}) / (2 c)   (eq. 9 with 2.3's L_s)
  double cap = std::min(in.length, out_segment.length) / (2 * out.radius_per_speed_sq);
  // Directions equal but for rounding (points on one line): no geometric blend, as for dR = 0;
  // the kink left, v ||dR|| per period, is far within the limits' rounding allowance.
  out.leg = out.dr_norm <= kCollinear ? 0.0 : std::min(in.length, out_segment.length) / 2;
  if (std::isfinite(corner_tolerance)) {
    // L_s ||dR|| / 4 <= corner_tolerance  <=>  v_t^2 <= 4 corner_tolerance / (||dR|| c)
    cap = std::min(cap, 4 * corner_tolerance / (out.dr_norm * out.radius_per_speed_sq));
    out.leg = std::min(out.leg, 4 * corner_tolerance / out.dr_norm);
  }
  out.geometric_speed_sq_cap = cap;
}

void transition_position(const Eigen::Ref<const Eigen::VectorXd>& corner_point, const Segment& in,
                         const Corner& corner, double speed, double tau,
                         Eigen::Ref<Eigen::VectorXd> out) {
  const double radius = transition_radius(corner, speed);
  const double half_a_tau_sq = 0.5 * corner.accel * tau * tau;
  out =
      corner_point + in.direction * (speed * tau - radius) + corner.accel_direction * half_a_tau_sq;
}

}  // namespace mrtsltp::planner
