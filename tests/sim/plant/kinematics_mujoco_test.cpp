// The MuJoCo model (models/robot6.xml) against the planner's kinematics (table 1), and the
// simulated robot (sim/plant/robot): loading and its errors, name mapping, the plant's parameters,
// the reducer under gravity, the bench's free motors, stepping, divergence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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
const PlantParameters kLoaded = plant_preset(PlantPreset::Loaded);
// The kinematics tests put the links exactly at q: on the bench the links are the motor angles.
const PlantParameters kBench = plant_preset(PlantPreset::PaperBench);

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
  Robot plant(kModel, kBench);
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
  Robot plant(kModel, kBench);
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
  Robot plant(kModel, kLoaded, 2);
  const mjModel* m = plant.model();
  for (int i = 0; i < 6; ++i) {
    const std::string n = std::to_string(i + 1);
    const int j = mj_name2id(m, mjOBJ_JOINT, ("j" + n).c_str());
    ASSERT_GE(j, 0);
    EXPECT_TRUE(m->jnt_limited[j]) << "j" << n;
    EXPECT_NEAR(m->jnt_range[2 * j], robot::paper_robot().ranges[i].min_deg * kPi / 180.0, 1e-15);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], robot::paper_robot().ranges[i].max_deg * kPi / 180.0,
                1e-15);
    // The rotor carries the reflected inertia J N^2 and the friction; the link none of them.
    const int r = mj_name2id(m, mjOBJ_JOINT, ("m" + n).c_str());
    ASSERT_GE(r, 0);
    const auto a = static_cast<std::size_t>(i);
    const double ratio = kLoaded.gear_ratio[a];
    EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[r]],
                     kLoaded.rotor_inertia_kgm2[a] * ratio * ratio);
    EXPECT_DOUBLE_EQ(m->dof_frictionloss[m->jnt_dofadr[r]], kLoaded.coulomb_friction_nm[a]);
    EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[r]], kLoaded.viscous_friction_nms_rad[a]);
    EXPECT_EQ(m->dof_armature[m->jnt_dofadr[j]], 0.0);
    const int t = mj_name2id(m, mjOBJ_TENDON, ("twist" + n).c_str());
    ASSERT_GE(t, 0);
    EXPECT_DOUBLE_EQ(m->tendon_stiffness[t], kLoaded.joint_stiffness_nm_rad[a]);
    EXPECT_GT(m->tendon_damping[t], 0.0);
    // The drive's load inertia: the rotor's and at least the link's own.
    EXPECT_GT(plant.drive_inertia(i), m->dof_armature[m->jnt_dofadr[r]]);
  }
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);  // damping (the brakes) implicit
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.0005);
  EXPECT_LT(m->opt.gravity[2], -9.0);
  EXPECT_GE(m->vis.global.offwidth, 1280);
  EXPECT_GE(m->vis.global.offheight, 720);
  for (int g = 0; g < m->ngeom; ++g) EXPECT_EQ(m->geom_contype[g] | m->geom_conaffinity[g], 0);
  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  // A 6 kg payload arm of this size weighs 27-54 kg with its base; plus the 5 kg payload.
  EXPECT_GT(mass, 20.0 + kLoaded.payload_kg);
  EXPECT_LT(mass, 55.0 + kLoaded.payload_kg);
}

// The stretched arm: upper arm and forearm horizontal, where the shoulder carries the most.
robot::Vector6d horizontal_pose() {
  robot::Vector6d q = robot::Vector6d::Zero();
  q(1) = kPi / 2;                   // theta_2 = 0: upper arm along x_0
  q(2) = -std::atan2(425.0, 85.0);  // forearm along x_0 too
  return q;
}

TEST(Robot, ReducerTwistCarriesGravityAsTorqueOverStiffness) {
  // Braked motors, the arm stretched: each link hangs on its reducer, and stays (the start state
  // is an equilibrium of the dynamics). The shoulder's twist times its stiffness is the moment of
  // the weights beyond it about its axis, computed here from the bodies' masses and centres.
  Robot plant(kModel, kLoaded, 2);
  plant.set_joint_positions(horizontal_pose());
  for (int i = 0; i < 6; ++i) plant.set_brake(i, true);
  for (int k = 0; k < 300; ++k) plant.step();
  // Only the brakes' creep, torque / 1e7 N m s/rad: the shoulder's 100 N m move it 1e-5 rad/s.
  EXPECT_LT(plant.joint_velocities().cwiseAbs().maxCoeff(), 1e-4);
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int link2 = mj_name2id(m, mjOBJ_BODY, "link2");
  const Eigen::Map<const Eigen::Vector3d> axis_point(d->xanchor + 3 * m->body_jntadr[link2]);
  const Eigen::Map<const Eigen::Vector3d> axis(d->xaxis + 3 * m->body_jntadr[link2]);
  double moment = 0.0;
  for (int b = link2; b < m->nbody; ++b) {  // link2's subtree: the bodies after it in the tree
    const Eigen::Map<const Eigen::Vector3d> com(d->xipos + 3 * b);
    const Eigen::Vector3d weight(0, 0, -9.81 * m->body_mass[b]);
    moment += axis.dot((com - axis_point).cross(weight));
  }
  const double twist = plant.motor_position(1) - plant.joint_positions()(1);
  EXPECT_GT(std::abs(moment), 50.0);  // N m: the stretched arm with its payload
  EXPECT_NEAR(twist * kLoaded.joint_stiffness_nm_rad[1], -moment, 0.01 * std::abs(moment));
}

TEST(Robot, OnThePaperBenchTheMotorsTurnFreelyAndTheLinksShowThem) {
  PlantParameters bench = plant_preset(PlantPreset::PaperBench);
  bench.coulomb_friction_nm.fill(0.0);  // a frictionless motor: a = torque / (J N^2)
  Robot plant(kModel, bench, 4);
  robot::Vector6d q0;
  q0 << -1.0, 0.2, 0.3, -1.0, -0.5, -1.0;
  plant.set_joint_positions(q0);
  const double torque = 20.0, t = 0.05;
  for (int i = 0; i < 6; ++i) plant.set_motor_torque(i, torque);
  for (int k = 0; k < 50; ++k) plant.step();
  for (int i = 0; i < 6; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const double inertia = bench.rotor_inertia_kgm2[a] * bench.gear_ratio[a] * bench.gear_ratio[a];
    // Semi-implicit Euler over n steps of h: q = a h^2 n (n + 1) / 2.
    const double h = 0.00025, n = t / h;
    EXPECT_NEAR(plant.motor_position(i) - q0(i), torque / inertia * h * h * n * (n + 1) / 2,
                1e-4 * torque / inertia * t * t)  // the rotor bodies' own 1e-7 kg m^2 and couplings
        << "axis " << i + 1;
    EXPECT_EQ(plant.joint_positions()(i), plant.motor_position(i));
  }
  EXPECT_NEAR(plant.time(), t, 1e-12);
}

TEST(Robot, SubstepsSplitTheControlPeriod) {
  Robot plant(kModel, kLoaded, 4);
  EXPECT_DOUBLE_EQ(plant.model()->opt.timestep, 0.00025);
  plant.step();
  plant.step();
  EXPECT_NEAR(plant.time(), 0.002, 1e-15);
  EXPECT_THROW(Robot(kModel, kLoaded, 0), std::invalid_argument);
}

TEST(Robot, DivergingPhysicsIsReportedWithItsTimeAndLeavesNoLogFile) {
  // MuJoCo's own handler would append its warning to MUJOCO_LOG.TXT in the working folder.
  const std::filesystem::path folder = std::filesystem::path(testing::TempDir()) / "diverge";
  std::filesystem::create_directories(folder);
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(folder);
  Robot plant(kModel, kLoaded, 2);
  plant.set_joint_positions(robot::Vector6d::Zero());
  plant.step();
  plant.set_motor_torque(5, 1e9);  // N m on the wrist rotor: an acceleration beyond 1e10 rad/s^2
  double when = -1;
  try {
    for (int k = 0; k < 10; ++k) plant.step();
  } catch (const PhysicsDiverged& e) {
    when = e.time_s();
    EXPECT_NE(std::string(e.what()).find("physics diverged"), std::string::npos) << e.what();
  }
  std::filesystem::current_path(before);
  EXPECT_GE(when, 0.001);
  EXPECT_LE(when, 0.0015);
  EXPECT_FALSE(std::filesystem::exists(folder / "MUJOCO_LOG.TXT"));
}

TEST(Robot, LoadErrorsNameTheFileAndTheCause) {
  const std::string missing = testing::TempDir() + "/no-such-plant.xml";
  try {
    Robot plant(missing, kLoaded);
    FAIL() << "a missing file loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const auto error_of = [](const std::string& path) {
    try {
      Robot plant(path, kLoaded);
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
  EXPECT_NE(error_of(edited_model("no-m2", "name=\"m2\"", "name=\"rotor_two\"")).find("'m2'"),
            std::string::npos);
  EXPECT_NE(
      error_of(edited_model("no-twist4", "name=\"twist4\"", "name=\"spring4\"")).find("'twist4'"),
      std::string::npos);
  EXPECT_NE(error_of(edited_model("servo1", "<motor name=\"act1\" joint=\"m1\"",
                                  "<position name=\"act1\" joint=\"m1\" kp=\"100\""))
                .find("not a motor"),
            std::string::npos);
  EXPECT_NE(error_of(edited_model("no-tcp", "name=\"tcp\"", "name=\"flange_site\"")).find("'tcp'"),
            std::string::npos);
}

TEST(Robot, RejectsNonFiniteInput) {
  Robot plant(kModel, kLoaded);
  EXPECT_THROW(plant.set_joint_positions(robot::Vector6d::Constant(std::nan(""))),
               std::invalid_argument);
  EXPECT_THROW(plant.set_motor_torque(6, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::sim
