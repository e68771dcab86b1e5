// joint_input: the planner's input of a scenario. Task-space pieces become joint positions on the
// geometric path (checked by forward kinematics), joined without a repeated point; unreachable
// poses are reported at their piece's line in the file.
#include <gtest/gtest.h>

#include <cmath>

#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"
#include "test_support.hpp"

namespace mrtsltp::sim {
namespace {

using ScenarioJointInput = ScenarioDirectory;

// Section 5.2's line and arc (the paper's points), as pieces of one path.
const char* const kLineThenArc = R"(path:
  pieces:
    - kind: line
      start_mm: [93.59, 214.0, -63.34]
      end_mm: [98.09, 55.47, -537.7]
      orientation: [[-0.8979, 0.0653, 0.4354], [-0.2155, 0.7972, -0.5640], [-0.3839, -0.6002, -0.7017]]
      speed_mm_s: 1250
    - kind: arc
      middle_mm: [161.6, 3.531, -407.3]
      end_mm: [245.8, 17.6, -270.1]
      speed_mm_s: 800
)";

Eigen::Vector3d tool_position(const Eigen::VectorXd& q) {
  return robot::forward_kinematics(robot::paper_robot(), q).translation();
}

TEST_F(ScenarioJointInput, ALineIsOnTheLine) {
  const Scenario s = load_scenario(write("line.yaml", R"(path:
  rough_period_s: 0.002
  pieces:
    - kind: line
      start_mm: [93.59, 214.0, -63.34]
      end_mm: [98.09, 55.47, -537.7]
      orientation: [[-0.8979, 0.0653, 0.4354], [-0.2155, 0.7972, -0.5640], [-0.3839, -0.6002, -0.7017]]
      speed_mm_s: 1250
      profile: trapezoidal
      accel_mm_s2: 20000
)"));
  const planner::Waypoints input = joint_input(s);
  const TaskPiece& piece = s.path.pieces[0];
  const Eigen::Vector3d direction = (piece.end - piece.start).normalized();
  const double length = (piece.end - piece.start).norm();
  ASSERT_GT(input.positions.size(), 100u);
  ASSERT_EQ(input.times.size(), input.positions.size());
  double previous_s = -1;
  for (std::size_t k = 0; k < input.positions.size(); ++k) {
    const Eigen::Vector3d p = tool_position(input.positions[k]);
    const double along = (p - piece.start).dot(direction);
    EXPECT_LT((p - piece.start - along * direction).norm(), 1e-6) << "sample " << k;
    EXPECT_GE(along, previous_s - 1e-9) << "sample " << k;
    EXPECT_LE(along, length + 1e-6);
    EXPECT_TRUE(robot::forward_kinematics(robot::paper_robot(), input.positions[k])
                    .linear()
                    .isApprox(piece.start_orientation, 1e-9));
    previous_s = along;
  }
  EXPECT_LT((tool_position(input.positions.front()) - piece.start).norm(), 1e-6);
  EXPECT_LT((tool_position(input.positions.back()) - piece.end).norm(), 1e-6);
  EXPECT_EQ(input.times.front(), 0);
  EXPECT_NEAR(input.times[1], 0.002, 1e-15);
}

TEST_F(ScenarioJointInput, JoinedPiecesShareTheirJoinOnce) {
  const Scenario s = load_scenario(write("joined.yaml", kLineThenArc));
  const planner::Waypoints input = joint_input(s);
  const TaskPiece& line = s.path.pieces[0];
  const TaskPiece& arc = s.path.pieces[1];
  const robot::TaskPath line_path = robot::TaskPath::line(
      Eigen::Translation3d(line.start) * Eigen::Isometry3d(line.start_orientation),
      Eigen::Translation3d(line.end) * Eigen::Isometry3d(line.end_orientation));
  // Constant feed, 2 ms: the line's samples, then the arc's without its first (the line's end).
  const std::size_t line_samples =
      static_cast<std::size_t>(std::ceil(line_path.length_mm() / 1250 / 0.002 - 1e-6)) + 1;
  ASSERT_GT(input.positions.size(), line_samples);
  EXPECT_LT((tool_position(input.positions[line_samples - 1]) - line.end).norm(), 1e-6);
  for (std::size_t k = 1; k < input.times.size(); ++k) {
    ASSERT_GT(input.times[k], input.times[k - 1]) << "sample " << k;
    EXPECT_LT((input.positions[k] - input.positions[k - 1]).cwiseAbs().maxCoeff(), 0.1)
        << "sample " << k;
  }
  // The arc's samples lie on the circle through its three points.
  const Eigen::Vector3d a = arc.start, b = arc.middle, c = arc.end;
  const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d w = ab.cross(ac);
  const Eigen::Vector3d centre =
      a + (ac.squaredNorm() * w.cross(ab) + ab.squaredNorm() * ac.cross(w)) / (2 * w.squaredNorm());
  const double radius = (a - centre).norm();
  for (std::size_t k = line_samples; k < input.positions.size(); ++k) {
    const Eigen::Vector3d p = tool_position(input.positions[k]);
    EXPECT_NEAR((p - centre).norm(), radius, 1e-6) << "sample " << k;
    EXPECT_NEAR((p - centre).dot(normal), 0, 1e-6) << "sample " << k;
  }
  EXPECT_LT((tool_position(input.positions.back()) - arc.end).norm(), 1e-6);
}

TEST_F(ScenarioJointInput, AnUnreachablePoseNamesTheFileAndThePiecesLine) {
  const Scenario s = load_scenario(write("far.yaml", std::string(kLineThenArc) + R"(    - kind: line
      end_mm: [2000, 17.6, -270.1]
      speed_mm_s: 800
)"));
  try {
    joint_input(s);
    ADD_FAILURE() << "an unreachable line was accepted";
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    const std::string prefix = s.file + ":12: path.pieces[2]: ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    EXPECT_NE(message.find("out of reach"), std::string::npos) << message;
  }
}

TEST_F(ScenarioJointInput, APaperCaseIsThePapersJointPath) {
  const planner::Waypoints input =
      joint_input(load_scenario(write("arc.yaml", "path: {paper_case: 4.3-arc}\n")));
  const planner::Waypoints expected = robot::paper_joint_path("4.3-arc");
  ASSERT_EQ(input.positions.size(), 202u);
  EXPECT_EQ(input.times, expected.times);
  for (std::size_t k = 0; k < input.positions.size(); ++k)
    EXPECT_EQ(input.positions[k], expected.positions[k]);
}

TEST_F(ScenarioJointInput, JointPositionsPassThrough) {
  const planner::Waypoints input = joint_input(load_scenario(
      write("joints.yaml",
            "path:\n  joints:\n    positions: [[0, 0, 0, 0, 0, 0], [0.1, 0, 0, 0, 0, 0.2]]\n")));
  ASSERT_EQ(input.positions.size(), 2u);
  EXPECT_EQ(input.positions[1], (Eigen::VectorXd(6) << 0.1, 0, 0, 0, 0, 0.2).finished());
  EXPECT_TRUE(input.times.empty());  // unlimited feed
}

}  // namespace
}  // namespace mrtsltp::sim
