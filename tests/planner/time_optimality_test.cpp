// The time-optimal reference (time_optimal.hpp) checked against closed forms and for convergence,
// and the planner's durations against it on the exact path the planner follows (same limits, same
// corner deviations): the reference is a lower bound of any timing of that path.
#include "time_optimal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "trajectory_check.hpp"

namespace mrtsltp::planner {
namespace {

using testing::BlendedPath;
using testing::time_optimal_duration;

const AxisLimits kPaperLimits{Eigen::VectorXd::Constant(6, 4.0),
                              Eigen::VectorXd::Constant(6, 30.0)};

// Rest to rest along a straight line of length `length` at generalized limits v, a.
double trapezoid(double length, double v, double a) {
  return length >= v * v / a ? length / v + v / a : 2 * std::sqrt(length / a);
}

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index j = 0;
  for (const double x : values) v[j++] = x;
  return v;
}

TEST(TimeOptimalReference, StraightLineIsTheTrapezoid) {
  const Eigen::VectorXd vmax = vec({1, 2, 4}), amax = vec({10, 3, 30});
  const Eigen::VectorXd direction = vec({0.3, -0.5, 0.8}).normalized();
  // Generalized limits along the line (eq. 3): min_j V_j / |R_j| and likewise for A.
  const double v = (vmax.array() / direction.array().abs()).minCoeff();
  const double a = (amax.array() / direction.array().abs()).minCoeff();
  for (const double length : {0.01, 0.1, 2.0}) {  // triangle and trapezoid
    const BlendedPath path{{Eigen::VectorXd::Zero(3), length * direction}, {}, {}};
    const double expected = trapezoid(length, v, a);
    EXPECT_NEAR(time_optimal_duration(path, vmax, amax, 1e-4), expected, 2e-4 * expected) << length;
  }
}

TEST(TimeOptimalReference, SharpCornerIsPassedAtRest) {
  // Two segments at 90 degrees without a transition: two trapezoids.
  const Eigen::VectorXd vmax = vec({1, 1}), amax = vec({5, 5});
  const BlendedPath path{{vec({0, 0}), vec({1, 0}), vec({1, 0.5})}, {0.0}, {0.0}};
  const double expected = trapezoid(1, 1, 5) + trapezoid(0.5, 1, 5);
  EXPECT_NEAR(time_optimal_duration(path, vmax, amax, 1e-4), expected, 2e-4 * expected);
}

TEST(TimeOptimalReference, ReversalTurnsBackAtItsCusp) {
  // Out and back along one line with a transition of legs 0.2: the curve runs on the line to
  // 0.1 short of the corner and back (its cusp), so the path is that line twice, at rest between.
  const Eigen::VectorXd vmax = vec({1, 1}), amax = vec({5, 5});
  const BlendedPath path{{vec({0, 0}), vec({1, 0}), vec({0, 0})}, {0.2}, {0.2}};
  const double expected = 2 * trapezoid(0.9, 1, 5);
  EXPECT_NEAR(time_optimal_duration(path, vmax, amax, 1e-4), expected, 2e-4 * expected);
}

TEST(TimeOptimalReference, CurvatureSlowsTheTransition) {
  // A 90-degree corner: the lateral acceleration v^2 kappa of its transition curve must stay
  // within the axes' limits, so a tighter curve (legs 0.01 instead of 0.3) takes longer, and the
  // sharp corner, passed at rest, longest. No path can beat one axis's own rest-to-rest move.
  const Eigen::VectorXd vmax = vec({1, 1}), amax = vec({5, 5});
  const std::vector<Eigen::VectorXd> corner{vec({0, 0}), vec({1, 0}), vec({1, 1})};
  const double wide = time_optimal_duration({corner, {0.3}, {0.3}}, vmax, amax, 1e-4);
  const double tight = time_optimal_duration({corner, {0.01}, {0.01}}, vmax, amax, 1e-4);
  const double sharp = time_optimal_duration({corner, {0.0}, {0.0}}, vmax, amax, 1e-4);
  EXPECT_LT(wide, tight);
  EXPECT_LT(tight, sharp);
  EXPECT_GT(wide, trapezoid(1, 1, 5));
}

std::vector<std::vector<Eigen::VectorXd>> sharp_polylines(int count) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::vector<Eigen::VectorXd>> paths;
  for (int trial = 0; trial < count; ++trial) {
    std::vector<Eigen::VectorXd> q{Eigen::VectorXd::Zero(6)};
    for (int i = 0; i < 12; ++i) {
      Eigen::VectorXd p(6);
      for (int j = 0; j < 6; ++j) p[j] = q.back()[j] + 0.8 * u(rng);
      q.push_back(p);
    }
    paths.push_back(q);
  }
  return paths;
}

std::vector<Eigen::VectorXd> dense_curve(int n) {
  std::vector<Eigen::VectorXd> q;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd p(6);
    for (int j = 0; j < 6; ++j)
      p[j] = 0.8 * std::sin(2 * M_PI * (0.5 + 0.3 * j) * i / (n - 1.0) + j);
    q.push_back(p);
  }
  return q;
}

TEST(TimeOptimalReference, TracedPathIsTheOneTheSamplesFollow) {
  for (const auto& points : {sharp_polylines(1).front(), dense_curve(1000)}) {
    const testing::TracedRun run = testing::plan_and_trace(kPaperLimits, {}, points);
    EXPECT_LT(testing::distance_from_path(run.path, run.samples), 1e-9);
    // The check can fail: with every leg 10 % longer, the samples are off the path.
    BlendedPath wrong = run.path;
    for (double& leg : wrong.leg_in) leg *= 1.1;
    for (double& leg : wrong.leg_out) leg *= 1.1;
    EXPECT_GT(testing::distance_from_path(wrong, run.samples), 1e-7);
  }
}

TEST(TimeOptimalReference, HalvingTheStepChangesItByLessThanATenthOfAPercent) {
  std::vector<std::vector<Eigen::VectorXd>> corpus = sharp_polylines(3);
  corpus.push_back(dense_curve(1000));
  for (const auto& points : corpus) {
    const testing::TracedRun run = testing::plan_and_trace(kPaperLimits, {}, points);
    // On the path as traced, and with every transition as wide as the largest (bench/).
    const double deviation = testing::max_corner_deviation(run.path);
    for (const BlendedPath& path : {run.path, testing::widened(run.path, deviation)}) {
      const double coarse = time_optimal_duration(path, kPaperLimits.max_velocity,
                                                  kPaperLimits.max_acceleration, 2e-4);
      const double fine = time_optimal_duration(path, kPaperLimits.max_velocity,
                                                kPaperLimits.max_acceleration, 1e-4);
      EXPECT_LT(std::abs(coarse - fine), 1e-3 * fine) << coarse << " vs " << fine;
    }
  }
}

// Planned duration / time-optimal on the same path; nothing may beat the optimum.
double ratio_to_optimal(const std::vector<Eigen::VectorXd>& points) {
  const testing::TracedRun run = testing::plan_and_trace(kPaperLimits, {}, points);
  const double optimal = time_optimal_duration(run.path, kPaperLimits.max_velocity,
                                               kPaperLimits.max_acceleration, 1e-4);
  std::printf("  planned %.4f s, time-optimal on the same path %.4f s, ratio %.4f\n", run.duration,
              optimal, run.duration / optimal);
  // The planned duration counts whole periods: up to one period of rounding.
  EXPECT_GE(run.duration + 1e-3, optimal * (1 - 1e-3))
      << "beats the optimum: the reference is wrong";
  return run.duration / optimal;
}

// Regression guards, not the goal (docs/planner.md, README "Performance": the goal of issue 13 is
// median <= 1.01, max <= 1.03).
TEST(TimeOptimality, DenseSmoothCurve) { EXPECT_LT(ratio_to_optimal(dense_curve(1000)), 1.10); }

TEST(TimeOptimality, SharpRandomPolylines) {
  for (const auto& points : sharp_polylines(5)) EXPECT_LT(ratio_to_optimal(points), 1.10);
}

// Issue 13's goal, against the optimum with every corner as wide as the run's largest deviation
// (what a time-optimal path follower given that deviation does; bench/optimality_bench.cpp has
// the whole corpus): median <= 1.01 and max <= 1.03 over sharp polylines and a dense curve.
struct GoalRatios {
  double median, max;
};
GoalRatios ratios_at_max_deviation(Blend blend) {
  PlannerOptions options;
  options.blend = blend;
  std::vector<std::vector<Eigen::VectorXd>> corpus = sharp_polylines(6);
  corpus.push_back(dense_curve(1000));
  std::vector<double> ratios;
  for (const auto& points : corpus) {
    const testing::TracedRun run = testing::plan_and_trace(kPaperLimits, options, points);
    const BlendedPath wide = testing::widened(run.path, testing::max_corner_deviation(run.path));
    ratios.push_back(run.duration / time_optimal_duration(wide, kPaperLimits.max_velocity,
                                                          kPaperLimits.max_acceleration, 1e-4));
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("  %s: median %.4f, max %.4f\n", blend_name(blend), ratios[ratios.size() / 2],
              ratios.back());
  return {ratios[ratios.size() / 2], ratios.back()};
}

TEST(TimeOptimality, TheGeometricBlendMeetsTheGoalAtTheSameCornerDeviation) {
  const GoalRatios r = ratios_at_max_deviation(Blend::Geometric);
  EXPECT_LE(r.median, 1.01);
  EXPECT_LE(r.max, 1.03);
}

TEST(TimeOptimality, ThePapersBlendFailsTheSameGoal) {
  // Its transitions are as tight as they are slow (L_s = c v_t^2), far below the widest corner.
  const GoalRatios r = ratios_at_max_deviation(Blend::Paper);
  EXPECT_TRUE(r.median > 1.01 || r.max > 1.03) << r.median << " " << r.max;
}

}  // namespace
}  // namespace mrtsltp::planner
