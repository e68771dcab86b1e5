// The paper's section 4.3 case through the streaming planner: the arc of 202 inverse-kinematics
// points with velocity tuning (the robot's path, robot/path.hpp, as the planner's input).
#include <gtest/gtest.h>

#include <cmath>

#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/robot/path.hpp"
#include "planner_run.hpp"

namespace mrtsltp::robot {
namespace {

using planner::testing::check_run;
using planner::testing::Command;
using planner::testing::speeds;

TEST(RealtimeCommands, PaperSection43ArcWithVelocityTuning) {
  // The paper's case exactly: the 4.3 arc (202 IK points at 2 ms, feeds L / 2 ms), look-ahead
  // 100, 1 ms; velocity reduced to 1/10 at 400 ms, then ten times the current (override 1) at
  // 1500 ms. Expected shape (Figs. 22-24): the same path, slower between the commands, the
  // limits kept throughout, and a longer duration than without tuning.
  const planner::Waypoints arc = paper_joint_path("4.3-arc");
  const planner::AxisLimits limits{Eigen::VectorXd::Constant(6, 4.0),
                                   Eigen::VectorXd::Constant(6, 30.0)};
  std::vector<double> feeds(arc.positions.size(), 0);
  for (std::size_t i = 1; i < arc.positions.size(); ++i)
    feeds[i] = (arc.positions[i] - arc.positions[i - 1]).norm() / 0.002;
  const auto plain =
      planner::testing::run_planner(limits, planner::PlannerOptions{}, arc.positions, feeds);
  const auto tuned = planner::testing::run_planner(
      limits, planner::PlannerOptions{}, arc.positions, feeds, 5'000'000,
      {{Command::Override, 0.4, 0.1}, {Command::Override, 1.5, 1.0}});
  EXPECT_TRUE(check_run(limits, planner::PlannerOptions{}, arc.positions, tuned).failures.empty());
  EXPECT_GT(tuned.samples.size(), plain.samples.size() + 500);
  const auto v_plain = speeds(plain.samples, 1e-3), v_tuned = speeds(tuned.samples, 1e-3);
  for (std::size_t k = 0; k < 400; ++k)
    ASSERT_EQ(v_tuned[k], v_plain[k]) << "identical before the command";
  // Braking from at most 4 rad/s per axis at 30 rad/s^2 takes < 0.25 s: from 0.65 s to 1.5 s the
  // generalized speed is within a tenth of the largest segment cap min(V_F, V_max,i) (eq. 3).
  double largest_cap = 0;
  for (std::size_t i = 1; i < arc.positions.size(); ++i) {
    const Eigen::VectorXd r = (arc.positions[i] - arc.positions[i - 1]).normalized();
    largest_cap = std::max(largest_cap, std::min(feeds[i], 4.0 / r.cwiseAbs().maxCoeff()));
  }
  for (std::size_t k = 650; k < 1500; ++k) ASSERT_LE(v_tuned[k], 0.1 * largest_cap + 1e-9) << k;
  double fastest = 0;
  for (double v : v_plain) fastest = std::max(fastest, v);
  double after = 0;
  for (std::size_t k = 1500; k < v_tuned.size(); ++k) after = std::max(after, v_tuned[k]);
  EXPECT_GT(after, 0.3 * fastest) << "the speed comes back after the x10 command";
}

}  // namespace
}  // namespace mrtsltp::robot
