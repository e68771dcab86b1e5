// Property tests of the streaming planner (MRTSLTP): thousands of seeded random polylines, each
// checked for every invariant of shared/DESIGN.md by the independent checker (trajectory_check).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mrtsltp/planner/realtime.hpp"
#include "planner_run.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp {
namespace {

using testing::CheckInput;
using testing::check_trajectory;
using testing::distinct_points;
using testing::run_planner;

// Uniform in [-1, 1]^n from the test's own generator (Eigen's Random() uses the global rand()).
Eigen::VectorXd random_vector(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) v[j] = u(rng);
  return v;
}

struct RandomCase {
  AxisLimits limits;
  PlannerOptions options;
  std::vector<Eigen::VectorXd> points;
  std::vector<double> feeds;
};

// Random polylines with the shapes that break planners: sharp corners, 180-degree reversals,
// repeated points, collinear and nearly collinear runs, tiny and long segments.
RandomCase random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  auto pick = [&](std::initializer_list<int> v) { return *(v.begin() + static_cast<int>(u(rng) * v.size())); };
  RandomCase c;
  const int n = pick({1, 2, 3, 6, 6, 7});
  c.limits.max_velocity = Eigen::VectorXd(n);
  c.limits.max_acceleration = Eigen::VectorXd(n);
  for (int j = 0; j < n; ++j) {
    c.limits.max_velocity[j] = 0.5 + 4 * u(rng);
    c.limits.max_acceleration[j] = 2 + 40 * u(rng);
  }
  c.options.lookahead = pick({1, 2, 3, 5, 10, 100});
  c.options.period = pick({1, 1, 2}) * 1e-3;
  const int m = 2 + static_cast<int>(u(rng) * 30);
  Eigen::VectorXd q = random_vector(rng, n);
  c.points.push_back(q);
  c.feeds.push_back(0);
  const bool with_feeds = u(rng) < 0.4;
  for (int i = 1; i < m; ++i) {
    const double kind = u(rng);
    const Eigen::VectorXd& last = c.points.back();
    Eigen::VectorXd next;
    if (kind < 0.1 && c.points.size() >= 2) {
      next = c.points[c.points.size() - 2];  // 180-degree reversal
    } else if (kind < 0.2) {
      next = last;  // repeated point
    } else if (kind < 0.3 && c.points.size() >= 2) {
      next = last + (last - c.points[c.points.size() - 2]) * (0.1 + 2 * u(rng));  // collinear
    } else if (kind < 0.38 && c.points.size() >= 2) {
      next = last + (last - c.points[c.points.size() - 2]) * (0.3 + u(rng)) + random_vector(rng, n) * 1e-7;
    } else if (kind < 0.45) {
      next = last + random_vector(rng, n) * 1e-6;  // tiny segment
    } else {
      next = last + random_vector(rng, n) * (u(rng) < 0.8 ? 0.3 : 1.5);
    }
    c.points.push_back(next);
    c.feeds.push_back(with_feeds ? 0.05 + 3 * u(rng) : std::numeric_limits<double>::infinity());
  }
  if (distinct_points(c.points).size() < 2) c.points.push_back(c.points.back() + Eigen::VectorXd::Ones(n) * 0.1), c.feeds.push_back(1);
  if (!with_feeds) c.feeds.clear();
  return c;
}

void expect_valid(const RandomCase& c, const char* label, std::uint64_t seed) {
  const auto run = run_planner(c.limits, c.options, c.points, c.feeds);
  CheckInput in;
  in.polyline = distinct_points(c.points);
  in.max_velocity = c.limits.max_velocity;
  in.max_acceleration = c.limits.max_acceleration;
  in.period = c.options.period;
  in.max_corner_deviation = c.options.max_corner_deviation;
  const auto result = check_trajectory(in, run.samples);
  ASSERT_TRUE(result.failures.empty()) << label << " seed " << seed << ": " << result.failures.front()
                                       << " (axes " << c.limits.axes() << ", points " << c.points.size()
                                       << ", k " << c.options.lookahead << ")";
  EXPECT_EQ(run.segments, static_cast<std::int64_t>(in.polyline.size()) - 1);
}

TEST(RealtimePlannerProperty, RandomPolylinesKeepEveryInvariant) {
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    std::mt19937_64 rng(seed);
    expect_valid(random_case(rng), "random", seed);
    if (HasFatalFailure()) return;
  }
}

TEST(RealtimePlannerProperty, CornerToleranceIsHonouredAtEveryCorner) {
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    std::mt19937_64 rng(seed * 7919);
    RandomCase c = random_case(rng);
    c.options.max_corner_deviation = std::pow(10.0, -1 - 4 * std::uniform_real_distribution<double>(0, 1)(rng));
    expect_valid(c, "tolerance", seed);
    if (HasFatalFailure()) return;
  }
}

TEST(RealtimePlannerProperty, SharpCornersWithSmallWindows) {
  // Zig-zags sharper than 90 degrees, where the paper's greedy reverse pass overestimates the
  // start speed of a sliding window (DESIGN.md); every window size from 1 to 6.
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    RandomCase c;
    c.limits = {Eigen::Vector2d(2, 3), Eigen::Vector2d(10, 20)};
    c.options.lookahead = 1 + static_cast<int>(seed % 6);
    Eigen::Vector2d q(0, 0);
    c.points.push_back(q);
    for (int i = 0; i < 25; ++i) {
      q += Eigen::Vector2d((i % 2 ? -0.8 : 1.0) * (1 + 0.3 * u(rng)), 0.2 * u(rng) + 0.1);
      c.points.push_back(q);
    }
    expect_valid(c, "zigzag", seed);
    if (HasFatalFailure()) return;
  }
}

TEST(RealtimePlannerProperty, ManyAxesAndOneAxis) {
  for (int n : {1, 32}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      std::mt19937_64 rng(seed);
      RandomCase c;
      c.limits = {Eigen::VectorXd::Constant(n, 2.0), Eigen::VectorXd::Constant(n, 15.0)};
      c.options.lookahead = static_cast<int>(1 + seed % 12);
      for (int i = 0; i < 15; ++i) c.points.push_back(random_vector(rng, n));
      expect_valid(c, n == 1 ? "one axis" : "32 axes", seed);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(RealtimePlannerProperty, HugeSegmentsWithLargeLimits) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    RandomCase c;
    c.limits = {Eigen::VectorXd::Constant(3, 500.0), Eigen::VectorXd::Constant(3, 4000.0)};
    for (int i = 0; i < 6; ++i) c.points.push_back(random_vector(rng, 3) * 1000);
    expect_valid(c, "huge", seed);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace mrtsltp
