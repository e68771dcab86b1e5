// Segment geometry (eq. 1-3) and transitions (2.2, 2.3, 2.6), each against an independent
// derivation: brute-force scaling for eq. 3, numerical integration of the parabola for eq. 5-10.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "segment.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {
namespace {

Eigen::VectorXd uniform(std::mt19937_64& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) v[j] = u(rng);
  return v;
}

// The largest s with |s u_j| <= bound_j for every j, by bisection: the definition behind eq. 3.
double bisect_scale(const Eigen::VectorXd& u, const Eigen::VectorXd& bound) {
  double lo = 0, hi = 1e12;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((mid * u).cwiseAbs().array() <= bound.array()).all() ? lo = mid : hi = mid;
  }
  return lo;
}

TEST(SegmentGeometry, GeneralizedLimitsAreTheLargestScaleWithinEveryAxis) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % 8;
    const AxisLimits limits{uniform(rng, n, 0.1, 5), uniform(rng, n, 1, 50)};
    Eigen::VectorXd from = uniform(rng, n, -3, 3), to = uniform(rng, n, -3, 3);
    if (n > 1 && trial % 3 == 0) to[trial % n] = from[trial % n];  // an axis that does not move
    Segment s;
    s.direction.resize(n);
    describe_segment(from, to, limits, s);
    EXPECT_NEAR(s.length, (to - from).norm(), 1e-15 * (1 + s.length));
    EXPECT_NEAR(s.direction.norm(), 1.0, 1e-15);
    EXPECT_NEAR(s.max_velocity, bisect_scale(s.direction, limits.max_velocity),
                1e-9 * s.max_velocity);
    EXPECT_NEAR(s.max_acceleration, bisect_scale(s.direction, limits.max_acceleration),
                1e-9 * s.max_acceleration);
  }
}

TEST(SegmentGeometry, AxesThatDoNotMoveDoNotLimit) {
  const AxisLimits limits{Eigen::Vector3d(1, 0.01, 2), Eigen::Vector3d(10, 0.1, 20)};
  Segment s;
  s.direction.resize(3);
  describe_segment(Eigen::Vector3d(0, 5, 0), Eigen::Vector3d(3, 5, 4), limits, s);
  // Only axes 1 and 3 move (R = 0.6, 0, 0.8): V = min(1 / 0.6, 2 / 0.8) = 1.666..., eq. 3 with
  // |R_ij| and the zero component skipped.
  EXPECT_DOUBLE_EQ(s.max_velocity, 1 / 0.6);
  EXPECT_DOUBLE_EQ(s.max_acceleration, 10 / 0.6);
  describe_segment(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-3, 0, 0), limits, s);
  EXPECT_DOUBLE_EQ(s.max_velocity, 1.0);  // a negative cosine limits like a positive one
}

struct CornerCase {
  AxisLimits limits;
  Segment in, out;
  Corner corner;
  Eigen::VectorXd point;
};

CornerCase random_corner(std::mt19937_64& rng, int n) {
  CornerCase c;
  c.limits = {uniform(rng, n, 0.5, 4), uniform(rng, n, 2, 40)};
  c.in.direction.resize(n);
  c.out.direction.resize(n);
  c.corner.accel_direction.resize(n);
  const Eigen::VectorXd a = uniform(rng, n, -1, 1), b = uniform(rng, n, -1, 1),
                        p = uniform(rng, n, -1, 1);
  c.point = b;
  describe_segment(a, b, c.limits, c.in);
  describe_segment(b, p, c.limits, c.out);
  describe_corner(c.in, c.out, c.limits, std::numeric_limits<double>::infinity(), c.corner);
  return c;
}

TEST(Transition, ParabolaJoinsBothSegmentsTangentiallyWithinTheAxisLimits) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % 7;
    const CornerCase c = random_corner(rng, n);
    if (c.corner.dr_norm == 0) continue;
    const double speed = std::sqrt(c.corner.geometric_speed_sq_cap) *
                         std::uniform_real_distribution<double>(0.01, 1)(rng);
    const double radius = transition_radius(c.corner, speed);
    const double tm = transition_duration(c.corner, speed);
    EXPECT_NEAR(tm, 2 * radius / speed, 1e-12 * tm);  // eq. 5 and 7 agree
    EXPECT_LE(radius, 0.5 * std::min(c.in.length, c.out.length) * (1 + 1e-12));  // 2.3
    Eigen::VectorXd q(n), q_prev(n), q_next(n);
    // Ends: position and velocity (finite differences) match the straight segments.
    transition_position(c.point, c.in, c.corner, speed, 0, q);
    EXPECT_LT((q - (c.point - radius * c.in.direction)).norm(), 1e-12);
    transition_position(c.point, c.in, c.corner, speed, tm, q);
    EXPECT_LT((q - (c.point + radius * c.out.direction)).norm(), 1e-12)
        << "eq. 6-7: the end is L_s along R_{i+1}";
    // The position is quadratic in t, so central differences are exact up to rounding.
    const double h = tm / 400;
    transition_position(c.point, c.in, c.corner, speed, tm - h, q_prev);
    transition_position(c.point, c.in, c.corner, speed, tm + h, q_next);
    EXPECT_LT(((q_next - q_prev) / (2 * h) - speed * c.out.direction).norm(), 1e-9 * (1 + speed));
    // Inside: per-axis velocity and acceleration within the limits, farthest point L_s ||dR|| / 4.
    double farthest = 0;
    for (int i = 1; i < 200; ++i) {
      const double t = tm * i / 200;
      transition_position(c.point, c.in, c.corner, speed, t, q);
      transition_position(c.point, c.in, c.corner, speed, t - h, q_prev);
      transition_position(c.point, c.in, c.corner, speed, t + h, q_next);
      const Eigen::VectorXd v = (q_next - q_prev) / (2 * h);
      const Eigen::VectorXd acc = (q_next - 2 * q + q_prev) / (h * h);
      for (int j = 0; j < n; ++j) {
        EXPECT_LE(
            std::abs(v[j]),
            speed * std::max(std::abs(c.in.direction[j]), std::abs(c.out.direction[j])) + 1e-9);
        EXPECT_LE(std::abs(acc[j]), c.limits.max_acceleration[j] * (1 + 1e-9) +
                                        8e-16 * (1 + q.cwiseAbs().maxCoeff()) / (h * h));
      }
      farthest = std::max(farthest, (q - c.point).norm());
    }
    // The midpoint is at L_s ||dR|| / 4 from the corner, and the path is closest to it there.
    transition_position(c.point, c.in, c.corner, speed, tm / 2, q);
    EXPECT_NEAR((q - c.point).norm(), radius * c.corner.dr_norm / 4, 1e-12 * (1 + radius));
  }
}

TEST(Transition, SpeedFromRadiusMatchesEquationNine) {
  // v_t = sqrt(2 A_p L_s / ||dR||) (eq. 9) inverts L_s = c v_t^2 (eq. 10 corrected: v_t squared).
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    const CornerCase c = random_corner(rng, 6);
    const double radius = 0.5 * std::min(c.in.length, c.out.length);
    const double vt = std::sqrt(2 * c.corner.accel * radius / c.corner.dr_norm);
    EXPECT_NEAR(transition_radius(c.corner, vt), radius, 1e-12 * radius);
    EXPECT_NEAR(vt * vt, c.corner.geometric_speed_sq_cap, 1e-12 * vt * vt);
  }
}

TEST(Transition, IdenticalDirectionsHaveNoTransition) {
  const AxisLimits limits{Eigen::Vector2d(1, 1), Eigen::Vector2d(5, 5)};
  Segment a, b;
  a.direction.resize(2);
  b.direction.resize(2);
  describe_segment(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), limits, a);
  describe_segment(Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 6), limits, b);
  Corner c;
  c.accel_direction.resize(2);
  describe_corner(a, b, limits, std::numeric_limits<double>::infinity(), c);
  EXPECT_EQ(c.dr_norm, 0.0);
  EXPECT_EQ(transition_radius(c, 10.0), 0.0);
  EXPECT_EQ(transition_duration(c, 10.0), 0.0);
  EXPECT_TRUE(std::isinf(c.geometric_speed_sq_cap));
}

TEST(Transition, CornerToleranceCapsTheDeviation) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 500; ++trial) {
    CornerCase c = random_corner(rng, 3);
    const double tolerance = 1e-4 * (1 + trial);
    describe_corner(c.in, c.out, c.limits, tolerance, c.corner);
    const double radius = c.corner.radius_per_speed_sq * c.corner.geometric_speed_sq_cap;
    EXPECT_LE(radius * c.corner.dr_norm / 4, tolerance * (1 + 1e-12));
  }
}

}  // namespace
}  // namespace mrtsltp::planner
