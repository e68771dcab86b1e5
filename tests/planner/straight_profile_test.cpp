// The straight part's trapezoid (2.5, eq. 14-16): distance, speed and duration against closed
// forms, continuity, and the time-optimal duration for a single segment.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "straight_profile.hpp"

namespace mrtsltp::planner {
namespace {

TEST(StraightProfile, ReachesTheEndAtTheEndSpeedWithinTheRate) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    const double length = std::pow(10.0, -6 + 7 * u(rng)), accel = 0.5 + 50 * u(rng);
    const double cap = 0.05 + 5 * u(rng);
    const double v0 = cap * u(rng);
    // An end speed the length can reach: |v1^2 - v0^2| <= 2 A L.
    const double lo = std::max(0.0, v0 * v0 - 2 * accel * length),
                 hi = std::min(cap * cap, v0 * v0 + 2 * accel * length);
    const double w1 = lo + (hi - lo) * u(rng);
    const StraightProfile p = plan_straight(length, v0 * v0, w1, cap, accel);
    EXPECT_NEAR(p.distance_at(p.duration()), length, 1e-12 * (1 + length));
    EXPECT_NEAR(p.speed_at(p.duration()), std::sqrt(w1), 1e-9 * (1 + cap));
    EXPECT_NEAR(p.speed_at(0), v0, 1e-12);
    EXPECT_LE(p.cruise_speed, cap * (1 + 1e-12) + 1e-12);
    EXPECT_LE(std::abs(p.first_rate), accel * (1 + 1e-9));
    EXPECT_LE(std::abs(p.last_rate), accel * (1 + 1e-9));
    // Distance is the integral of speed: check by the trapezoidal rule on a fine grid.
    double integral = 0, previous = p.speed_at(0);
    const int steps = 2000;
    for (int i = 1; i <= steps; ++i) {
      const double v = p.speed_at(p.duration() * i / steps);
      integral += 0.5 * (v + previous) * p.duration() / steps;
      previous = v;
    }
    // Exact on each linear piece; each of the two kinks costs at most peak * step / 2.
    EXPECT_NEAR(integral, length, p.cruise_speed * p.duration() / steps + 1e-12);
  }
}

TEST(StraightProfile, SingleSegmentFromRestToRestIsTimeOptimal) {
  // Bang-bang with a cruise: T = L / V + V / A when L >= V^2 / A, else 2 sqrt(L / A).
  for (double length : {1e-6, 0.01, 0.1, 1.0, 10.0}) {
    for (double cap : {0.1, 1.0, 4.0}) {
      const double accel = 7.5;
      const StraightProfile p = plan_straight(length, 0, 0, cap, accel);
      const double optimal =
          length >= cap * cap / accel ? length / cap + cap / accel : 2 * std::sqrt(length / accel);
      EXPECT_NEAR(p.duration(), optimal, 1e-12 * optimal);
    }
  }
}

TEST(StraightProfile, FasterThanTheCapSlowsDownAtOnce) {
  // After an override decrease: from 2 to the cap 0.5 at A = 4 takes (4 - 0.25) / 8 of the length.
  const StraightProfile p = plan_straight(10, 4, 0.25, 0.5, 4);
  EXPECT_DOUBLE_EQ(p.first_rate, -4);
  EXPECT_NEAR(p.distance_at(p.first_time), 3.75 / 8, 1e-12);
  EXPECT_NEAR(p.speed_at(p.first_time + 1e-9), 0.5, 1e-12);
  EXPECT_NEAR(p.distance_at(p.duration()), 10, 1e-12);
}

TEST(StraightProfile, StopEndsAtRestAfterTheBrakingDistance) {
  // Stop command (3.2): v^2 / (2 A) on a straight segment.
  const StraightProfile p = plan_straight(10, 9, 0, 0, 6);
  EXPECT_DOUBLE_EQ(p.length, 9.0 / 12);
  EXPECT_NEAR(p.duration(), 3.0 / 6, 1e-12);
  EXPECT_EQ(p.speed_at(p.duration()), 0);
  // Not enough room: brake over the whole length to the end speed the look-ahead chose.
  const StraightProfile q = plan_straight(0.5, 9, 3, 0, 6);
  EXPECT_DOUBLE_EQ(q.length, 0.5);
  EXPECT_NEAR(q.first_rate, -6, 1e-12);
}

}  // namespace
}  // namespace mrtsltp::planner
