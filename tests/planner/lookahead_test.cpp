// MSLTP's reverse and forward passes (2.4, 2.5) against a direct reading of the physics: the
// straight part L_c = L - c_s w_s - c_e w_e must be >= 0 and take the speed from w_s to w_e at
// no more than A (|w_e - w_s| <= 2 A L_c). The closed forms in lookahead.cpp must agree with a
// generic solver of these inequalities, on both sides of 90-degree corners.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lookahead.hpp"

namespace mrtsltp::planner {
namespace {

struct Interval {
  double lo = 0, hi = 0;
  bool empty() const { return lo > hi; }
  void require(double a, double b) {  // a y <= b
    if (a > 0)
      hi = std::min(hi, b / a);
    else if (a < 0)
      lo = std::max(lo, b / a);
    else if (b < -1e-12)
      lo = 1, hi = 0;  // 0 <= b, up to rounding
  }
};

// The end speeds^2 reachable from start speed^2 x over the segment, within [0, end_bound].
Interval reachable_ends(const WindowSegment& s, double start_c, double x, double end_bound) {
  Interval y{0, end_bound};
  const double two_a = 2 * s.accel, ce = s.end_radius_per_speed_sq;
  const double free_length = s.length - start_c * x;
  y.require(ce, free_length);                          // L_c >= 0
  y.require(1 + two_a * ce, x + two_a * free_length);  // accelerate: y - x <= 2 A L_c
  y.require(two_a * ce - 1, two_a * free_length - x);  // decelerate: x - y <= 2 A L_c
  return y;
}

bool feasible(const WindowSegment& s, double start_c, double x, double end_bound) {
  return !reachable_ends(s, start_c, x, end_bound).empty();
}

WindowSegment random_segment(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  WindowSegment s;
  s.length = std::pow(10.0, -4 + 5 * u(rng));
  s.accel = 1 + 50 * u(rng);
  // c = ||dR|| / (2 A_p) spans corners from nearly straight to reversals (||dR|| = 2, A_p >= A).
  s.end_radius_per_speed_sq = u(rng) < 0.1 ? 0.0 : 2 * u(rng) / (2 * s.accel * (0.3 + 2 * u(rng)));
  s.end_speed_sq_cap = 20 * u(rng);
  return s;
}

TEST(ReversePass, ClosedFormIsTheLargestStartFromWhichTheEndIsReachable) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int sharp = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const WindowSegment s = random_segment(rng);
    const double start_c = u(rng) < 0.1 ? 0.0 : 2 * u(rng) / (2 * s.accel * (0.3 + 2 * u(rng)));
    const double start_cap = 20 * u(rng);
    const double end_bound = u(rng) < 0.3 ? 0.0 : 20 * u(rng);
    if (1 - 2 * s.accel * start_c < 0) ++sharp;
    const double bound = reverse_bound(s, start_c, start_cap, end_bound);
    ASSERT_GE(bound, 0);
    ASSERT_LE(bound, start_cap);
    EXPECT_TRUE(feasible(s, start_c, bound * (1 - 1e-12), end_bound)) << "trial " << trial;
    if (bound < start_cap * (1 - 1e-9)) {
      const double above = bound * (1 + 1e-9) + 1e-15;
      EXPECT_FALSE(feasible(s, start_c, above, end_bound))
          << "trial " << trial << ": not the largest";
    }
  }
  EXPECT_GT(sharp, 1000) << "the random corners must include many sharper than 90 degrees";
}

TEST(ForwardStep, TakesTheLargestReachableEndSpeed) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    const WindowSegment s = random_segment(rng);
    const double start_radius = s.length * 0.5 * u(rng);
    const double end_bound = 20 * u(rng);
    // A start the reverse pass admits: feasible with the start's radius committed.
    WindowSegment rest = s;
    rest.length -= start_radius;
    const double start_max = reverse_bound(rest, 0.0, 1e300, end_bound);
    const double x = start_max * u(rng);
    const double y = forward_bound(s, x, start_radius, end_bound);
    const Interval ends = reachable_ends(rest, 0.0, x, end_bound);
    ASSERT_FALSE(ends.empty());
    EXPECT_NEAR(y, ends.hi, 1e-9 * (1 + ends.hi)) << "trial " << trial;
  }
}

TEST(ForwardStep, StartAtTheReverseBoundOfANinetyDegreeLikeCornerKeepsTheEndCap) {
  // The plan_fuzzer's finding: the reverse pass chose the start so that the segment brakes
  // exactly over its length (x = D up to rounding), and the end corner had 2 A c within rounding
  // of 1 (beta ~ 0). The lower bound (x - D) / beta was then a quotient of two rounding errors, an
  // arbitrary end speed far above the corner's cap. The end must stay within its bound.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    WindowSegment s = random_segment(rng);
    const double beta = (u(rng) - 0.5) * 1e-12;
    s.end_radius_per_speed_sq = (1 - beta) / (2 * s.accel);
    const double start_radius = s.length * 0.5 * u(rng);
    const double end_bound = 20 * u(rng);
    WindowSegment rest = s;
    rest.length -= start_radius;
    const double x = reverse_bound(rest, 0.0, 1e300, end_bound);
    const double y = forward_bound(s, x, start_radius, end_bound);
    ASSERT_LE(y, end_bound * (1 + 1e-12)) << "trial " << trial << ", 1 - 2 A c = " << beta;
  }
}

TEST(PlanWindow, EverySegmentOfThePlanIsExecutableAndEndsAtRest) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 3000; ++trial) {
    const int count = 1 + trial % 40;
    std::vector<WindowSegment> w(static_cast<std::size_t>(count));
    for (auto& s : w) s = random_segment(rng);
    std::vector<double> speeds(w.size());
    plan_window(w.data(), count, 0.0, 0.0, speeds.data());
    EXPECT_EQ(speeds.back(), 0.0);
    double start = 0, start_c = 0;
    for (int j = 0; j < count; ++j) {
      const auto& s = w[static_cast<std::size_t>(j)];
      const double end = speeds[static_cast<std::size_t>(j)];
      if (j + 1 < count) {
        EXPECT_LE(end, s.end_speed_sq_cap);
      }
      const Interval ends = reachable_ends(s, start_c, start, 1e300);
      EXPECT_GE(end, ends.lo - 1e-9 * (1 + ends.lo)) << "trial " << trial << " segment " << j;
      EXPECT_LE(end, ends.hi + 1e-9 * (1 + ends.hi)) << "trial " << trial << " segment " << j;
      start = end;
      start_c = s.end_radius_per_speed_sq;
    }
  }
}

TEST(ReversePass, SharpCornerBlendCannotBeTakenAtTheGreedySpeed) {
  // A reversal (c = 1 / A_p with A_p = A: 2 A c = 2) at the start of a short segment: the paper's
  // reverse pass would allow w_s = w_e + 2 A L, but a blend that fast needs L_s = c w_s > L.
  WindowSegment s;
  s.length = 0.01;
  s.accel = 10;
  const double start_c = 1 / s.accel;
  const double greedy = 0 + 2 * s.accel * s.length;
  const double exact = reverse_bound(s, start_c, 1e9, 0.0);
  EXPECT_LT(exact, greedy);
  EXPECT_FALSE(feasible(s, start_c, greedy, 0.0));
  EXPECT_TRUE(feasible(s, start_c, exact, 0.0));
  EXPECT_NEAR(exact, 2 * s.accel * s.length / 3, 1e-15);  // (1 + 2 A c) w = 2 A L
}

}  // namespace
}  // namespace mrtsltp::planner
