// The straight part's trapezoid (2.5, eq. 14-16): distance, speed and duration against closed
// forms, continuity, and the time-optimal duration for a single segment.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mrtsltp/planner/straight_profile.hpp"

namespace mrtsltp {
namespace {

TEST(StraightProfile, ReachesTheEndAtTheEndSpeedWithinTheRate) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    const double length = std::pow(10.0, -6 + 7 * u(rng)), accel = 0.5 + 50 * u(rng);
    const double cap = 0.05 + 5 * u(rng);
    const double v0 = cap * u(rng);
    // An end speed the length can reach: |v1^2 - v0^2| <= 2 A L.
    const double lo = std::max(0.0, v0 * v0 - 2 * accel * length), hi = std::min(cap * cap, v0 * v0 + 2 * accel * length);
    const double w1 = lo + (hi - lo) * u(rng);
    const StraightProfile p = plan_straight(length, v0 * v0, w1, cap, accel);
    EXPECT_NEAR(p.distance_at(p.duration()), length, 1e-12 * (1 + length));
    EXPECT_NEAR(p.speed_at(p.duration()), std::sqrt(w1), 1e-9 * (1 + cap));
    EXPECT_NEAR(p.speed_at(0), v0, 1e-12);
    EXPECT_LE(p.peak_speed, cap * (1 + 1e-12) + 1e-12);
    EXPECT_LE(p.accel, accel * (1 + 1e-9));
    EXPECT_LE(p.decel, accel * (1 + 1e-9));
    // Distance is the integral of speed: check by the trapezoidal rule on a fine grid.
    double integral = 0, previous = p.speed_at(0);
    const int steps = 2000;
    for (int i = 1; i <= steps; ++i) {
      const double v = p.speed_at(p.duration() * i / steps);
      integral += 0.5 * (v + previous) * p.duration() / steps;
      previous = v;
    }
    // Exact on each linear piece; each of the two kinks costs at most peak * step / 2.
    EXPECT_NEAR(integral, length, p.peak_speed * p.duration() / steps + 1e-12);
  }
}

TEST(StraightProfile, SingleSegmentFromRestToRestIsTimeOptimal) {
  // Bang-bang with a cruise: T = L / V + V / A when L >= V^2 / A, else 2 sqrt(L / A).
  for (double length : {1e-6, 0.01, 0.1, 1.0, 10.0}) {
    for (double cap : {0.1, 1.0, 4.0}) {
      const double accel = 7.5;
      const StraightProfile p = plan_straight(length, 0, 0, cap, accel);
      const double optimal = length >= cap * cap / accel ? length / cap + cap / accel : 2 * std::sqrt(length / accel);
      EXPECT_NEAR(p.duration(), optimal, 1e-12 * optimal);
    }
  }
}

}  // namespace
}  // namespace mrtsltp
