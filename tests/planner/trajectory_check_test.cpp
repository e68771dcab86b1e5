// The checker must catch what it checks: mutate a valid plan and expect each violation.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mrtsltp::planner
