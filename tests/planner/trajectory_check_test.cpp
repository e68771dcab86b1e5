// The checker must catch what it checks: mutate a valid plan and expect each violation.
#include <gtest/gtest.h>

#include <cmath>

#include "planner_run.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp::planner {
namespace {

struct Fixture {
  AxisLimits limits{Eigen::Vector2d(1, 1), Eigen::Vector2d(10, 10)};
  std::vector<Eigen::VectorXd> points{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                      Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0)};
  testing::CheckInput input() const {
    testing::CheckInput in;
    in.polyline = points;
    in.max_velocity = limits.max_velocity;
    in.max_acceleration = limits.max_acceleration;
    return in;
  }
  std::vector<Eigen::VectorXd> plan() const {
    return testing::run_planner(limits, PlannerOptions{}, points).samples;
  }
};

TEST(TrajectoryCheck, AcceptsAValidPlan) {
  Fixture f;
  EXPECT_TRUE(testing::check_trajectory(f.input(), f.plan()).failures.empty());
}

TEST(TrajectoryCheck, CatchesTooFastAndTooHardMotion) {
  Fixture f;
  auto in = f.input();
  in.period = 0.0009;  // the same samples read at a shorter period are 11 % faster
  const auto r = testing::check_trajectory(in, f.plan());
  ASSERT_FALSE(r.failures.empty());
  EXPECT_GT(r.max_velocity_ratio, 1.05);
  EXPECT_GT(r.max_acceleration_ratio, 1.2);
}

TEST(TrajectoryCheck, CatchesAnEndNotAtRestOrNotExact) {
  Fixture f;
  auto samples = f.plan();
  samples.pop_back();
  EXPECT_FALSE(testing::check_trajectory(f.input(), samples).failures.empty());
  samples = f.plan();
  samples.back()[0] += 1e-12;
  EXPECT_FALSE(testing::check_trajectory(f.input(), samples).failures.empty());
}

TEST(TrajectoryCheck, CatchesCornerCuttingAndGoingBack) {
  Fixture f;
  auto in = f.input();
  in.corner_tolerance = 1e-4;  // the plan was made without this tolerance
  EXPECT_FALSE(testing::check_trajectory(in, f.plan()).failures.empty());
  auto samples = f.plan();
  std::vector<Eigen::VectorXd> backwards(samples.begin(), samples.begin() + 400);
  backwards.insert(backwards.end(), samples.begin() + 300,
                   samples.end());  // jumps back along the path
  EXPECT_FALSE(testing::check_trajectory(f.input(), backwards).failures.empty());
}

// One axis, 0 -> 1 -> 1.0039 -> 0.5 (a collinear point, then a reversal), and a trajectory that
// turns back at `top`, as an S-filter (allowance 1e-3) cuts the reversal, ending at rest at 0.5.
testing::CheckInput reversal_input() {
  testing::CheckInput in;
  for (double x : {0.0, 1.0, 1.0039, 0.5}) in.polyline.push_back(Eigen::VectorXd::Constant(1, x));
  in.max_velocity = Eigen::VectorXd::Constant(1, 1.5);
  in.max_acceleration = Eigen::VectorXd::Constant(1, 1e4);
  in.extra_deviation = 1e-3;
  return in;
}

std::vector<Eigen::VectorXd> turning_back_at(double top) {
  const double pi = 3.14159265358979323846;
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k <= 1400; ++k)  // up, at most 1.13 per second
    q.push_back(Eigen::VectorXd::Constant(1, top * (1 - std::cos(pi * k / 1400)) / 2));
  for (int k = 1; k <= 800; ++k)  // down to rest at 0.5
    q.push_back(Eigen::VectorXd::Constant(1, 0.5 + (top - 0.5) * (1 + std::cos(pi * k / 800)) / 2));
  q.push_back(q.back());
  return q;
}

TEST(TrajectoryCheck, AReversalCutInsideTheZoneOfTheCornerBeforeIsOnThePath) {
  // Soak seed 1 019 604: the turn at 1.00291 is 0.99e-3 short of the reversal (within the filter's
  // allowance) and inside the zone of the corner at 1 (1.95e-3 + 1e-3 around it); the segment
  // between (3.9e-3) is longer than one period's travel can skip. A walk that stayed in that
  // corner found no way on; some assignment of the samples to the path exists.
  const auto result = testing::check_trajectory(reversal_input(), turning_back_at(1.00291));
  EXPECT_TRUE(result.failures.empty()) << result.failures.front();
  // Turning back before any zone of the reversal is off the path.
  const auto early = testing::check_trajectory(reversal_input(), turning_back_at(0.99));
  ASSERT_FALSE(early.failures.empty());
  EXPECT_NE(early.failures.front().find("is off the path or moves backwards"), std::string::npos);
}

}  // namespace
}  // namespace mrtsltp::planner
