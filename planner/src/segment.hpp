// Segment geometry, section 2.2 of the paper: generalized length, direction cosines (eq. 1-2) and
// the generalized maximum velocity and acceleration along the segment (eq. 3).
#pragma once

#include <Eigen/Core>

#include "mrtsltp/planner/limits.hpp"

namespace mrtsltp::planner {

struct Segment {
  double length = 0;          // L_i = ||q_{i+1} - q_i||, joint-space Euclidean norm
  Eigen::VectorXd direction;  // R_i = (q_{i+1} - q_i) / L_i, eq. 1 (unit vector)
  double max_velocity = 0;    // V_max,i, eq. 3: largest generalized speed with |v R_ij| <= V_max^j
  double max_acceleration = 0;  // A_max,i, eq. 3, likewise for acceleration
};

// Fills `out` for the segment from `from` to `to`; `out.direction` must already have the right
// size (no allocation). Requires from != to.
//
// Correction of eq. 3: the paper writes min_j V_max^j / R_ij; the direction cosines can be negative
// and zero, so the bound is min over the axes with R_ij != 0 of V_max^j / |R_ij| (an axis that does
// not move along the segment does not limit it).
void describe_segment(const Eigen::Ref<const Eigen::VectorXd>& from,
                      const Eigen::Ref<const Eigen::VectorXd>& to, const AxisLimits& limits,
                      Segment& out);

// min over j with u_j != 0 of bound_j / |u_j|: the largest scalar s with |s u_j| <= bound_j for all
// j. Used by eq. 3 (u = R_i) and by the transition acceleration A_p (u = dDR, section 2.2).
double largest_scale_within(const Eigen::Ref<const Eigen::VectorXd>& unit_vector,
                            const Eigen::VectorXd& per_axis_bound);

}  // namespace mrtsltp::planner
