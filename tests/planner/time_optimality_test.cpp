// How far the planner's durations are from time-optimal on the path they follow (same limits,
// same corner deviations): the phase-plane optimum of the trajectory's own geometric path
// (time_optimal.hpp) is a lower bound of any timing of that path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner_run.hpp"
#include "time_optimal.hpp"

namespace mrtsltp::planner {
namespace {

double ratio_to_optimal(const AxisLimits& limits, const std::vector<Eigen::VectorXd>& points,
                        PlannerOptions options = {}) {
  const auto run = testing::run_planner(limits, options, points);
  std::size_t end = run.samples.size() - 1;
  while (end > 0 && run.samples[end - 1] == run.samples.back()) --end;
  const double planned = static_cast<double>(end) * options.period;
  const double optimal = testing::time_optimal_duration(run.samples, limits.max_velocity,
                                                        limits.max_acceleration, 1e-4);
  std::printf("  planned %.4f s, time-optimal on the same path %.4f s, ratio %.3f\n", planned,
              optimal, planned / optimal);
  // The reference sees the path through chords between the samples, so it is accurate to about 2 %
  // (the planner's own samples are the path); nothing may beat it by more.
  EXPECT_GE(planned, optimal * 0.97) << "nothing beats the optimum: the reference is wrong";
  return planned / optimal;
}

const AxisLimits kPaperLimits{Eigen::VectorXd::Constant(6, 4.0),
                              Eigen::VectorXd::Constant(6, 30.0)};

TEST(TimeOptimality, DenseSmoothCurve) {
  std::vector<Eigen::VectorXd> q;
  for (int i = 0; i < 1000; ++i) {
    Eigen::VectorXd p(6);
    for (int j = 0; j < 6; ++j) p[j] = 0.8 * std::sin(2 * M_PI * (0.5 + 0.3 * j) * i / 999.0 + j);
    q.push_back(p);
  }
  EXPECT_LT(ratio_to_optimal(kPaperLimits, q), 1.10);
}

TEST(TimeOptimality, SharpRandomPolylines) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::VectorXd> q{Eigen::VectorXd::Zero(6)};
    for (int i = 0; i < 12; ++i) {
      Eigen::VectorXd p(6);
      for (int j = 0; j < 6; ++j) p[j] = q.back()[j] + 0.8 * u(rng);
      q.push_back(p);
    }
    EXPECT_LT(ratio_to_optimal(kPaperLimits, q), 1.10) << trial;
  }
}

}  // namespace
}  // namespace mrtsltp::planner
