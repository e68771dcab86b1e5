// The MuJoCo model (models/robot6.xml) against the planner's kinematics (table 1), and the
// simulated robot (sim/plant/robot): loading and its errors, name mapping, stepping, servos under
// gravity.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/sim/plant/robot.hpp"

namespace mrtsltp::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kModel = std::string(MRTSLTP_SOURCE_DIR) + "/models/robot6.xml";

robot::Vector6d random_in_range(std::mt19937_64& rng) {
  robot::Vector6d q;
  for (int i = 0; i < 6; ++i) {
    const robot::JointRange& r = robot::paper_robot().ranges[i];
    std::uniform_real_distribution<double> u(r.min_deg * kPi / 180.0, r.max_deg * kPi / 180.0);
    q(i) = u(rng);
  }
  return q;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of the model with one regex replaced, written next to the test's temporary files.
std::string edited_model(const std::string& name, const std::string& pattern,
                         const std::string& replacement) {
  const std::string text = std::regex_replace(read_file(kModel), std::regex(pattern), replacement);
  const std::string path = testing::TempDir() + "/" + name + ".xml";
  std::ofstream(path) << text;
  return path;
}

TEST(KinematicsMujoco, ToolSiteMatchesForwardKinematics) {
  Robot plant(kModel);
  std::mt19937_64 rng(17);
  double worst_mm = 0.0;
  double worst_rotation = 0.0;
  for (int n = 0; n < 5000; ++n) {
    const robot::Vector6d q = random_in_range(rng);
    plant.set_joint_positions(q);
    const Eigen::Isometry3d fk = robot::forward_kinematics(robot::paper_robot(), q);
    worst_mm = std::max(worst_mm, (plant.tcp_position_mm() - fk.translation()).norm());
    worst_rotation = std::max(worst_rotation, (plant.tcp_pose_mm().linear() - fk.linear()).norm());
  }
  EXPECT_LT(worst_mm, 1e-6);  // 1e-9 m
  EXPECT_LT(worst_rotation, 1e-9);
}

TEST(KinematicsMujoco, EveryBodyFrameIsItsDhFrame) {
  // Not only the tool: body i's frame is DH frame i, so the tree itself is table 1.
  Robot plant(kModel);
  const mjModel* m = plant.model();
  std::mt19937_64 rng(18);
  for (int n = 0; n < 1000; ++n) {
    const robot::Vector6d q = random_in_range(rng);
    plant.set_joint_positions(q);
    const auto frames = robot::forward_frames(robot::paper_robot(), q);
    for (int i = 0; i < 6; ++i) {
      const int body = mj_name2id(m, mjOBJ_BODY, ("link" + std::to_string(i + 1)).c_str());
      ASSERT_GE(body, 0);
      const Eigen::Vector3d p =
          1000.0 * Eigen::Map<const Eigen::Vector3d>(plant.data()->xpos + 3 * body);
      const Eigen::Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
          plant.data()->xmat + 9 * body);
      ASSERT_LT((p - frames[i].translation()).norm(), 1e-6) << "link" << i + 1;
      ASSERT_LT((r - frames[i].linear()).norm(), 1e-9) << "link" << i + 1;
    }
  }
}

TEST(KinematicsMujoco, ModelHasTable1RangesAndTheAgreedOptions) {
  Robot plant(kModel);
  const mjModel* m = plant.model();
  for (int i = 0; i < 6; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("j" + std::to_string(i + 1)).c_str());
    ASSERT_GE(j, 0);
    EXPECT_TRUE(m->jnt_limited[j]) << "j" << i + 1;
    EXPECT_NEAR(m->jnt_range[2 * j], robot::paper_robot().ranges[i].min_deg * kPi / 180.0, 1e-15);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], robot::paper_robot().ranges[i].max_deg * kPi / 180.0,
                1e-15);
    EXPECT_GT(m->dof_armature[m->jnt_dofadr[j]], 0.0);
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, ("act" + std::to_string(i + 1)).c_str());
    ASSERT_GE(a, 0);
    EXPECT_GT(plant.servo_kp(i), 0.0);
    EXPECT_GT(plant.servo_kv(i), 0.0);
    EXPECT_TRUE(m->actuator_forcelimited[a]);
  }
  EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  EXPECT_LT(m->opt.gravity[2], -9.0);
  EXPECT_GE(m->vis.global.offwidth, 1280);
  EXPECT_GE(m->vis.global.offheight, 720);
  for (int g = 0; g < m->ngeom; ++g) EXPECT_EQ(m->geom_contype[g] | m->geom_conaffinity[g], 0);
  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_GT(mass, 20.0);  // a 6 kg payload arm of this size: 27-54 kg with its base
  EXPECT_LT(mass, 55.0);
}

TEST(Robot, ServoHoldsPosesUnderGravity) {
  Robot plant(kModel);
  std::mt19937_64 rng(19);
  for (int n = 0; n < 10; ++n) {
    const robot::Vector6d target = random_in_range(rng);
    plant.set_joint_positions(target);
    plant.set_joint_velocities(robot::Vector6d::Zero());
    plant.set_ctrl(target);
    for (int k = 0; k < 1500; ++k) plant.step();
    const robot::Vector6d error = plant.joint_positions() - target;
    EXPECT_LT(error.cwiseAbs().maxCoeff(), 2e-3) << "target " << target.transpose();
    EXPECT_LT(plant.joint_velocities().cwiseAbs().maxCoeff(), 1e-3);
    // Gravity is on: the servos carry it, with a small steady sag on the shoulder.
    EXPECT_GT(plant.actuator_forces().cwiseAbs().maxCoeff(), 1.0);
  }
  // Arm stretched horizontally: the shoulder servo carries the most.
  robot::Vector6d horizontal = robot::Vector6d::Zero();
  horizontal(1) = kPi / 2;                   // theta_2 = 0: upper arm along x_0
  horizontal(2) = -std::atan2(425.0, 85.0);  // forearm along x_0 too
  plant.set_joint_positions(horizontal);
  plant.set_joint_velocities(robot::Vector6d::Zero());
  plant.set_ctrl(horizontal);
  for (int k = 0; k < 1500; ++k) plant.step();
  const robot::Vector6d sag = plant.joint_positions() - horizontal;
  EXPECT_GT(std::abs(sag(1)), 1e-5);
  EXPECT_LT(std::abs(sag(1)), 2e-3);
  EXPECT_GT(std::abs(plant.actuator_forces()(1)), 50.0);
}

TEST(Robot, FollowsARampWithVelocityFeedForwardThroughCtrl) {
  // ctrl = q_ref + (KV / KP) v_ref turns the servo's -KV qdot into KV (v_ref - qdot).
  Robot plant(kModel, 2);
  const double v = 0.5;  // rad/s on every joint
  robot::Vector6d q0;
  q0 << -1.0, 0.2, 0.3, -1.0, -0.5, -1.0;
  plant.set_joint_positions(q0);
  plant.set_joint_velocities(robot::Vector6d::Constant(v));
  double worst = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    robot::Vector6d ctrl;
    const robot::Vector6d ref = q0 + robot::Vector6d::Constant(v * k * Robot::kControlPeriod);
    for (int i = 0; i < 6; ++i) ctrl(i) = ref(i) + plant.servo_kv(i) / plant.servo_kp(i) * v;
    plant.set_ctrl(ctrl);
    plant.step();
    if (k > 200) worst = std::max(worst, (plant.joint_positions() - ref).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(plant.time(), 1.0, 1e-9);
}

TEST(Robot, SubstepsSplitTheControlPeriod) {
  Robot plant(kModel, 4);
  EXPECT_DOUBLE_EQ(plant.model()->opt.timestep, 0.00025);
  plant.step();
  plant.step();
  EXPECT_NEAR(plant.time(), 0.002, 1e-15);
  EXPECT_THROW(Robot(kModel, 0), std::invalid_argument);
}

TEST(Robot, ServoGainsCanBeOverridden) {
  Robot plant(kModel);
  plant.set_servo_gains(2, 1234.0, 56.0);
  EXPECT_EQ(plant.servo_kp(2), 1234.0);
  EXPECT_EQ(plant.servo_kv(2), 56.0);
  // The force follows the new gains: KP (ctrl - q) - KV qdot.
  plant.set_joint_positions(robot::Vector6d::Zero());
  robot::Vector6d ctrl = robot::Vector6d::Zero();
  ctrl(2) = 0.001;
  plant.set_ctrl(ctrl);
  plant.step();
  EXPECT_NEAR(plant.actuator_forces()(2), 1234.0 * 0.001, 1e-9);
  EXPECT_THROW(plant.set_servo_gains(6, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(plant.set_servo_gains(0, -1.0, 1.0), std::invalid_argument);
}

TEST(Robot, LoadErrorsNameTheFileAndTheCause) {
  const std::string missing = testing::TempDir() + "/no-such-plant.xml";
  try {
    Robot plant(missing);
    FAIL() << "a missing file loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const auto error_of = [](const std::string& path) {
    try {
      Robot plant(path);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  const std::string broken =
      error_of(edited_model("broken", "<worldbody>", "<worldbody><nonsense/>"));
  EXPECT_NE(broken.find("broken.xml"), std::string::npos) << broken;
  EXPECT_NE(broken.find("nonsense"), std::string::npos) << broken;  // MuJoCo's own message
  EXPECT_NE(error_of(edited_model("no-j6", "name=\"j6\"", "name=\"wrist_roll\"")).find("'j6'"),
            std::string::npos);
  EXPECT_NE(error_of(edited_model("no-act3", "name=\"act3\"", "name=\"servo3\"")).find("'act3'"),
            std::string::npos);
  EXPECT_NE(error_of(edited_model("no-tcp", "name=\"tcp\"", "name=\"flange_site\"")).find("'tcp'"),
            std::string::npos);
}

TEST(Robot, RejectsNonFiniteInput) {
  Robot plant(kModel);
  EXPECT_THROW(plant.set_joint_positions(robot::Vector6d::Constant(std::nan(""))),
               std::invalid_argument);
  EXPECT_THROW(plant.set_ctrl(robot::Vector6d::Constant(INFINITY)), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::sim
