// The S-type filter (4.1, eq. 31-33): unity DC gain, exact end, and the bounds derived in
// s_filter.hpp (jerk 2 A / (m T), corner cutting A T^2 (m^2 - 1) / 12), on planned trajectories.
#include <gtest/gtest.h>

#include <random>

#include "mrtsltp/planner/s_filter.hpp"
#include "planner_run.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp::planner {
namespace {

TEST(SFilter, StepResponseIsTheConvolutionOfTwoBoxes) {
  // The response to a unit step is the cumulative sum of the triangle kernel of length 2m - 1.
  const int m = 5;
  SFilter filter(m, Eigen::VectorXd::Zero(1));
  Eigen::VectorXd out(1);
  double expected = 0;
  for (int k = 0; k < 3 * m; ++k) {
    filter.push(Eigen::VectorXd::Ones(1), out);
    const int i = k;  // triangle weight of tap i: (min(i, 2m - 2 - i) + 1) / m^2
    if (i <= 2 * m - 2) expected += (std::min(i, 2 * m - 2 - i) + 1) / double(m * m);
    EXPECT_NEAR(out[0], std::min(expected, 1.0), 1e-15) << k;
  }
  EXPECT_EQ(out[0], 1.0);
  EXPECT_TRUE(filter.settled());
}

TEST(SFilter, OneTapPassesTheInputThrough) {
  SFilter filter(1, Eigen::Vector2d(1, 2));
  Eigen::VectorXd out(2);
  filter.push(Eigen::Vector2d(3, -4), out);
  EXPECT_EQ(out, Eigen::Vector2d(3, -4));
}

TEST(SFilter, RejectsZeroTaps) {
  EXPECT_THROW(SFilter(0, Eigen::VectorXd::Zero(1)), std::invalid_argument);
}

TEST(SFilter, TapsForJerkMeetTheLimit) {
  const Eigen::Vector3d accel(30, 10, 5), jerk(500, 1000, 50);
  const int m = s_filter_taps_for_jerk(accel, jerk, 0.001);
  EXPECT_TRUE((s_filter_jerk_bound(accel, m, 0.001).array() <= jerk.array()).all());
  EXPECT_FALSE((s_filter_jerk_bound(accel, m - 1, 0.001).array() <= jerk.array()).all());
  EXPECT_THROW(s_filter_taps_for_jerk(accel, Eigen::Vector3d(1, 0, 1), 0.001),
               std::invalid_argument);
}

TEST(SFilter, FilteredPlansKeepLimitsJerkBoundAndExactEnd) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 6, m = 1 + trial % 40;
    AxisLimits limits{Eigen::VectorXd::Constant(n, 1.5 + u(rng)),
                      Eigen::VectorXd::Constant(n, 20 + 10 * u(rng))};
    PlannerOptions options;
    options.lookahead = 1 + trial % 20;
    std::vector<Eigen::VectorXd> points;
    for (int i = 0; i < 8; ++i) {
      Eigen::VectorXd p(n);
      for (int j = 0; j < n; ++j) p[j] = u(rng);
      points.push_back(p);
    }
    const auto run = testing::run_planner(limits, options, points);
    const std::vector<Eigen::VectorXd> out = testing::filter_until_settled(run.samples, m);
    const double T = options.period;
    // Velocity, acceleration, exact end at rest, and the path within the filter's own allowance.
    testing::CheckInput in;
    in.polyline = testing::distinct_points(points);
    in.max_velocity = limits.max_velocity;
    in.max_acceleration = limits.max_acceleration;
    in.period = T;
    in.extra_deviation = s_filter_deviation_bound(limits.max_acceleration, m, T).norm();
    const auto result = testing::check_trajectory(in, out);
    ASSERT_TRUE(result.failures.empty()) << "trial " << trial << ": " << result.failures.front();
    // Jerk by third differences.
    const Eigen::VectorXd jerk_bound = s_filter_jerk_bound(limits.max_acceleration, m, T);
    for (std::size_t k = 3; k < out.size(); ++k) {
      const Eigen::VectorXd jerk =
          (out[k] - 3 * out[k - 1] + 3 * out[k - 2] - out[k - 3]) / (T * T * T);
      for (int j = 0; j < n; ++j) {
        ASSERT_LE(std::abs(jerk[j]), jerk_bound[j] * (1 + 1e-6) + 64e-16 / (T * T * T))
            << "trial " << trial << " k " << k;
      }
    }
    // Corner cutting: |filtered - input delayed by m - 1| within A T^2 (m^2 - 1) / 12 per axis.
    const Eigen::VectorXd cut = s_filter_deviation_bound(limits.max_acceleration, m, T);
    for (std::size_t k = m - 1; k < run.samples.size(); ++k) {
      const Eigen::VectorXd diff = out[k] - run.samples[k - (m - 1)];
      for (int j = 0; j < n; ++j)
        ASSERT_LE(std::abs(diff[j]), cut[j] * (1 + 1e-9) + 1e-12) << trial;
    }
  }
}

}  // namespace
}  // namespace mrtsltp::planner
