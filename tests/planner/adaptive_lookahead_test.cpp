// The adaptive look-ahead window (PlannerOptions::lookahead = kAdaptiveLookahead): it must plan
// as well as a very large fixed window (k = 2000) on every path, within 0.5 %, dense curves of
// thousands of points and random sharp polylines alike, while keeping every invariant; and under
// a small memory cap it must stay valid.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mrtsltp/planner/position_source.hpp"
#include "planner_run.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp::planner {
namespace {

using testing::distinct_points;
using testing::run_planner;

// Time until the trajectory comes to rest for good (the first of the final equal samples).
double duration(const testing::PlannedRun& run, double period) {
  std::size_t end = run.samples.size() - 1;
  while (end > 0 && run.samples[end - 1] == run.samples.back()) --end;
  return static_cast<double>(end) * period;
}

PlannerOptions with_lookahead(int k, int cap = PlannerOptions{}.max_lookahead) {
  PlannerOptions options;
  options.lookahead = k;
  options.max_lookahead = cap;
  return options;
}

// n points of a smooth 6-axis curve (sines of different frequencies), `turns` times over.
std::vector<Eigen::VectorXd> dense_curve(int n, double amplitude, double turns) {
  std::vector<Eigen::VectorXd> q;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd p(6);
    for (int j = 0; j < 6; ++j)
      p[j] = amplitude * std::sin(2 * M_PI * turns * (0.5 + 0.3 * j) * i / (n - 1.0) + j);
    q.push_back(p);
  }
  return q;
}

std::vector<Eigen::VectorXd> sharp_polyline(std::mt19937_64& rng, int n, double step) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::VectorXd> q{Eigen::VectorXd::Zero(6)};
  for (int i = 1; i < n; ++i) {
    Eigen::VectorXd p = q.back();
    for (int j = 0; j < 6; ++j) p[j] += step * u(rng);
    q.push_back(p);
  }
  return q;
}

// The most segments the planner held at once over the whole path.
int window_peak(const AxisLimits& limits, const PlannerOptions& options,
                const std::vector<Eigen::VectorXd>& q) {
  RealtimePlanner planner(limits, options, q.front());
  Waypoints waypoints{q, {}, {}};
  WaypointSource source(waypoints);
  Eigen::VectorXd out(limits.axes());
  do {
    fill_window(planner, source);
  } while (planner.next_sample(out) != PlannerStatus::Finished);
  return planner.window_peak();
}

const AxisLimits kLimits{Eigen::VectorXd::Constant(6, 4.0), Eigen::VectorXd::Constant(6, 30.0)};

void expect_valid(const AxisLimits& limits, const PlannerOptions& options,
                  const std::vector<Eigen::VectorXd>& points, const testing::PlannedRun& run) {
  const testing::CheckResult result = testing::check_run(limits, options, points, run);
  EXPECT_TRUE(result.failures.empty()) << result.failures.front();
}

// The default against k = 2000 (and the reason for it: the paper's k = 100 is far off here).
TEST(AdaptiveLookahead, DenseCurvesWithinHalfAPercentOfAWindowOf2000) {
  struct Case {
    int points;
    double amplitude, turns;
  };
  for (const Case c :
       {Case{6000, 0.8, 1.0}, Case{3000, 0.8, 1.0}, Case{6000, 2.0, 3.0}, Case{20000, 1.5, 2.0}}) {
    const auto q = dense_curve(c.points, c.amplitude, c.turns);
    const auto adaptive = run_planner(kLimits, with_lookahead(kAdaptiveLookahead), q);
    const auto wide = run_planner(kLimits, with_lookahead(2000), q);
    const double ratio = duration(adaptive, 1e-3) / duration(wide, 1e-3);
    std::printf("  %d points: auto %.4f s (window up to %d), k = 2000 %.4f s, ratio %.5f\n",
                c.points, duration(adaptive, 1e-3),
                window_peak(kLimits, with_lookahead(kAdaptiveLookahead), q), duration(wide, 1e-3),
                ratio);
    EXPECT_LE(ratio, 1.005) << c.points << " points";
    expect_valid(kLimits, with_lookahead(kAdaptiveLookahead), q, adaptive);
  }
}

TEST(AdaptiveLookahead, TheFixedWindowOfThePaperFailsTheSameBound) {
  // The bound above can fail: with k = 100 the 6000-point curve is far slower than with 2000.
  const auto q = dense_curve(6000, 0.8, 1.0);
  const double paper = duration(run_planner(kLimits, with_lookahead(100), q), 1e-3);
  const double wide = duration(run_planner(kLimits, with_lookahead(2000), q), 1e-3);
  std::printf("  k = 100 %.4f s, k = 2000 %.4f s, ratio %.4f\n", paper, wide, paper / wide);
  EXPECT_GT(paper / wide, 1.005);
}

TEST(AdaptiveLookahead, RandomPathsWithinHalfAPercentOfAWindowOf2000) {
  std::uniform_real_distribution<double> u(0, 1);
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    AxisLimits limits{Eigen::VectorXd(6), Eigen::VectorXd(6)};
    for (int j = 0; j < 6; ++j) {
      limits.max_velocity[j] = 0.5 + 4 * u(rng);
      limits.max_acceleration[j] = 2 + 40 * u(rng);
    }
    // Sharp polylines of long or short segments, and dense noisy curves.
    const double step = std::pow(10.0, -3 + 3 * u(rng));
    const int n = 20 + static_cast<int>(u(rng) * 600);
    std::vector<Eigen::VectorXd> q = sharp_polyline(rng, n, step);
    if (seed % 3 == 0) {
      q = dense_curve(n * 4, 0.5 + u(rng), 1 + 2 * u(rng));
      for (auto& p : q) p += Eigen::VectorXd::Constant(6, 1e-4 * (u(rng) - 0.5));
    }
    PlannerOptions adaptive_options = with_lookahead(kAdaptiveLookahead);
    PlannerOptions wide_options = with_lookahead(2000);
    // Every other seed with the geometric blend, whose window needs one corner more.
    adaptive_options.blend = wide_options.blend = seed % 2 ? Blend::Geometric : Blend::Paper;
    const auto adaptive = run_planner(limits, adaptive_options, q);
    const auto wide = run_planner(limits, wide_options, q);
    EXPECT_LE(duration(adaptive, 1e-3), duration(wide, 1e-3) * 1.005) << "seed " << seed;
    expect_valid(limits, adaptive_options, q, adaptive);
    if (HasFailure()) return;
  }
}

TEST(AdaptiveLookahead, TakesNoMoreThanThePlanDependsOn) {
  // Long segments at full speed: each corner's bound is its cap once the next segment is known,
  // so a few segments are enough however long the path is.
  std::mt19937_64 rng(3);
  const auto q = sharp_polyline(rng, 400, 2.0);
  const auto run = run_planner(kLimits, with_lookahead(kAdaptiveLookahead), q);
  expect_valid(kLimits, with_lookahead(kAdaptiveLookahead), q, run);
  EXPECT_LE(window_peak(kLimits, with_lookahead(kAdaptiveLookahead), q), 10);
}

TEST(AdaptiveLookahead, UnderASmallMemoryCapEveryInvariantHolds) {
  std::uniform_real_distribution<double> u(0, 1);
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    std::mt19937_64 rng(seed * 101);
    const int cap = 2 + static_cast<int>(u(rng) * 30);
    const double step = std::pow(10.0, -3 + 3 * u(rng));
    const auto q = seed % 2 ? sharp_polyline(rng, 10 + static_cast<int>(u(rng) * 200), step)
                            : dense_curve(50 + static_cast<int>(u(rng) * 2000), 1.0, 1.0);
    const PlannerOptions options = with_lookahead(kAdaptiveLookahead, cap);
    EXPECT_LE(window_peak(kLimits, options, q), cap) << "seed " << seed;
    expect_valid(kLimits, options, q, run_planner(kLimits, options, q));
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace mrtsltp::planner
