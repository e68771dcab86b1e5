// Good scenario files load to the expected values: the defaults, every section overridden, each
// path source (inline joints, a CSV, a paper case, task-space pieces), relative file names.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/ethercat/counts.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"
#include "test_support.hpp"

namespace mrtsltp::sim {
namespace {

using ScenarioValues = ScenarioDirectory;

TEST_F(ScenarioValues, AMinimalFileGetsTheDocumentedDefaults) {
  const std::string file = write("minimal.yaml", "path: {paper_case: 4.3-arc}\n");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.file, file);
  EXPECT_EQ(s.model_file, root() + "/models/robot6.xml");
  EXPECT_EQ(s.max_sim_time_s, 60);
  EXPECT_EQ(s.limits.max_velocity, Eigen::VectorXd::Constant(6, 4.0));
  EXPECT_EQ(s.limits.max_acceleration, Eigen::VectorXd::Constant(6, 30.0));
  const PlannerConfig planner;
  EXPECT_EQ(s.planner.options.lookahead, planner.options.lookahead);
  EXPECT_EQ(s.planner.options.lookahead, planner::kAdaptiveLookahead);  // docs/scenarios.md: auto
  EXPECT_EQ(s.planner.options.blend, planner::Blend::Geometric);  // docs/scenarios.md: geometric
  EXPECT_EQ(s.planner.options.period, planner.options.period);
  EXPECT_EQ(s.planner.planning_period_s, planner.planning_period_s);
  EXPECT_EQ(s.planner.buffer_samples, planner.buffer_samples);
  EXPECT_EQ(s.planner.filter_taps, 0);
  EXPECT_TRUE(std::isinf(s.planner.options.corner_tolerance));
  EXPECT_EQ(s.path.source, PathConfig::Source::PaperCase);
  EXPECT_EQ(s.path.paper_case, "4.3-arc");
  EXPECT_TRUE(s.events.empty());
  const ethercat::DriveParameters drive;
  EXPECT_EQ(s.drive.following_error_window_counts, drive.following_error_window_counts);
  EXPECT_EQ(s.drive.following_error_timeout_ms, drive.following_error_timeout_ms);
  EXPECT_EQ(s.drive.max_missed_frames, drive.max_missed_frames);
  EXPECT_EQ(s.drive.use_velocity_offset, drive.use_velocity_offset);
  EXPECT_EQ(s.drive.use_torque_offset, drive.use_torque_offset);
  const ethercat::BusParameters bus;
  EXPECT_EQ(s.bus.output_delay_cycles, bus.output_delay_cycles);
  EXPECT_EQ(s.bus.input_delay_cycles, bus.input_delay_cycles);
  EXPECT_EQ(s.bus.jitter_probability, 0);
  EXPECT_EQ(s.bus.loss_probability, 0);
  EXPECT_TRUE(s.bus.lost_cycles.empty());
  EXPECT_EQ(s.bus.seed, bus.seed);
  EXPECT_TRUE(s.faults.empty());
  EXPECT_FALSE(s.thresholds.max_joint_error_rad || s.thresholds.max_cartesian_error_mm ||
               s.thresholds.max_vel_ratio || s.thresholds.max_acc_ratio ||
               s.thresholds.max_duration_s);
  EXPECT_FALSE(s.thresholds.max_controller_frame_joint_error_rad ||
               s.thresholds.max_controller_frame_cartesian_error_mm ||
               s.thresholds.max_load_side_cartesian_error_mm ||
               s.thresholds.max_preset_contour_error_mm || s.thresholds.max_contour_error_mm ||
               s.thresholds.max_torque_ratio || s.thresholds.max_residual_vibration_mm ||
               s.thresholds.max_settling_time_s);
  EXPECT_TRUE(s.thresholds.must_end_at_rest);
  EXPECT_FALSE(s.thresholds.expected_fault.has_value());
  EXPECT_TRUE(s.render.enabled);
  EXPECT_TRUE(s.render.frame_times_s.empty());
  EXPECT_EQ(s.render.width, 1280);
  EXPECT_EQ(s.render.height, 720);
}

TEST_F(ScenarioValues, LookaheadAutoIsTheAdaptiveWindow) {
  const std::string file =
      write("auto.yaml", "planner: {lookahead: 50}\npath: {paper_case: 4.3-arc}\n");
  EXPECT_EQ(load_scenario(file).planner.options.lookahead, 50);
  const std::string automatic =
      write("auto2.yaml", "planner: {lookahead: auto}\npath: {paper_case: 4.3-arc}\n");
  EXPECT_EQ(load_scenario(automatic).planner.options.lookahead, planner::kAdaptiveLookahead);
  const std::string paper =
      write("paper.yaml", "planner: {blend: paper}\npath: {paper_case: 4.3-arc}\n");
  EXPECT_EQ(load_scenario(paper).planner.options.blend, planner::Blend::Paper);
}

TEST_F(ScenarioValues, EverySectionOverridden) {
  const std::string file = write("full.yaml", R"(name: full-example
description: |
  Every section, with values away from the defaults.
max_sim_time_s: 10
limits:
  max_velocity_rad_s: [1, 2, 3, 4, 5, 6]
  max_acceleration_rad_s2: 20
planner:
  lookahead: 50
  interpolation_period_s: 0.001
  planning_period_s: 0.01
  buffer_samples: 30
  filter_taps: 8
  corner_tolerance_rad: 0.01
path:
  joints:
    positions: [[0, 0, 0, 0, 0, 0], [0.1, 0, 0, 0, 0, 0], [0.1, 0.1, 0, 0, 0, 0]]
    times_s: [0, 0.1, 0.2]
events:
  - {at_s: 2.5, resume: true}
  - {at_s: 0.4, override: 0.1}
  - {at_s: 2.0, stop: true}
drive:
  use_velocity_offset: false
  use_torque_offset: false
  max_missed_frames: 5
  following_error_window_rad: 0.01
  following_error_timeout_ms: 20
bus:
  output_delay_cycles: 2
  input_delay_cycles: 3
  jitter_probability: 0.1
  loss_probability: 0.01
  lost_cycles: [500, 100]
  seed: 42
faults:
  - {at_s: 0.5, lose_frames_s: 0.01}
  - {at_s: 0.3, block_joint: 3}
thresholds:
  max_joint_error_rad: 0.001
  max_cartesian_error_mm: 1
  max_vel_ratio: 1.0
  max_acc_ratio: 1.05
  max_duration_s: 3
  max_controller_frame_joint_error_rad: 0.004
  max_controller_frame_cartesian_error_mm: 5
  max_load_side_cartesian_error_mm: 1.5
  max_preset_contour_error_mm: 0.2
  max_contour_error_mm: 0.7
  max_torque_ratio: 0.9
  max_residual_vibration_mm: 0.05
  max_settling_time_s: 0.25
  must_end_at_rest: false
  expected_fault: following_error
render:
  enabled: false
  frame_times_s: [1, 0.5]
  width: 640
  height: 360
)");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.name, "full-example");
  EXPECT_EQ(s.description, "Every section, with values away from the defaults.\n");
  EXPECT_EQ(s.max_sim_time_s, 10);
  EXPECT_EQ(s.limits.max_velocity, (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(s.limits.max_acceleration, Eigen::VectorXd::Constant(6, 20.0));
  EXPECT_EQ(s.planner.options.lookahead, 50);
  EXPECT_EQ(s.planner.planning_period_s, 0.01);
  EXPECT_EQ(s.planner.buffer_samples, 30);
  EXPECT_EQ(s.planner.filter_taps, 8);
  EXPECT_EQ(s.planner.options.corner_tolerance, 0.01);
  ASSERT_EQ(s.path.joints.positions.size(), 3u);
  EXPECT_EQ(s.path.joints.positions[2], (Eigen::VectorXd(6) << 0.1, 0.1, 0, 0, 0, 0).finished());
  EXPECT_EQ(s.path.joints.times, (std::vector<double>{0, 0.1, 0.2}));
  EXPECT_TRUE(s.path.joint_csv.empty());
  // Sorted by time.
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[0].kind, io::TimedCommand::Kind::FeedOverride);
  EXPECT_EQ(s.events[0].time, 0.4);
  EXPECT_EQ(s.events[0].factor, 0.1);
  EXPECT_EQ(s.events[1].kind, io::TimedCommand::Kind::Stop);
  EXPECT_EQ(s.events[1].time, 2.0);
  EXPECT_EQ(s.events[2].kind, io::TimedCommand::Kind::Resume);
  EXPECT_EQ(s.events[2].time, 2.5);
  EXPECT_FALSE(s.drive.use_velocity_offset);
  EXPECT_FALSE(s.drive.use_torque_offset);
  EXPECT_EQ(s.drive.max_missed_frames, 5u);
  EXPECT_EQ(s.drive.following_error_window_counts,
            static_cast<std::uint32_t>(std::round(0.01 * ethercat::counts_per_rad(20, 100.0))));
  EXPECT_EQ(s.drive.following_error_timeout_ms, 20u);
  EXPECT_EQ(s.bus.output_delay_cycles, 2u);
  EXPECT_EQ(s.bus.input_delay_cycles, 3u);
  EXPECT_EQ(s.bus.jitter_probability, 0.1);
  EXPECT_EQ(s.bus.loss_probability, 0.01);
  EXPECT_EQ(s.bus.lost_cycles, (std::vector<std::uint64_t>{100, 500}));
  EXPECT_EQ(s.bus.seed, 42u);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].kind, FaultInjection::Kind::BlockJoint);
  EXPECT_EQ(s.faults[0].time_s, 0.3);
  EXPECT_EQ(s.faults[0].axis, 2);  // joint 3 in the file
  EXPECT_EQ(s.faults[1].kind, FaultInjection::Kind::LoseFrames);
  EXPECT_EQ(s.faults[1].time_s, 0.5);
  EXPECT_EQ(s.faults[1].duration_s, 0.01);
  EXPECT_EQ(s.thresholds.max_joint_error_rad, 0.001);
  EXPECT_EQ(s.thresholds.max_cartesian_error_mm, 1.0);
  EXPECT_EQ(s.thresholds.max_vel_ratio, 1.0);
  EXPECT_EQ(s.thresholds.max_acc_ratio, 1.05);
  EXPECT_EQ(s.thresholds.max_duration_s, 3.0);
  EXPECT_EQ(s.thresholds.max_controller_frame_joint_error_rad, 0.004);
  EXPECT_EQ(s.thresholds.max_controller_frame_cartesian_error_mm, 5.0);
  EXPECT_EQ(s.thresholds.max_load_side_cartesian_error_mm, 1.5);
  EXPECT_EQ(s.thresholds.max_preset_contour_error_mm, 0.2);
  EXPECT_EQ(s.thresholds.max_contour_error_mm, 0.7);
  EXPECT_EQ(s.thresholds.max_torque_ratio, 0.9);
  EXPECT_EQ(s.thresholds.max_residual_vibration_mm, 0.05);
  EXPECT_EQ(s.thresholds.max_settling_time_s, 0.25);
  EXPECT_FALSE(s.thresholds.must_end_at_rest);
  EXPECT_EQ(s.thresholds.expected_fault, FaultKind::FollowingError);
  EXPECT_FALSE(s.render.enabled);
  EXPECT_EQ(s.render.frame_times_s, (std::vector<double>{0.5, 1}));
  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.height, 360);
}

TEST_F(ScenarioValues, BufferDefaultGrowsWithThePlanningPeriod) {
  const Scenario s = load_scenario(
      write("slow.yaml", "path: {paper_case: 4.3-arc}\nplanner: {planning_period_s: 0.1}\n"));
  EXPECT_EQ(s.planner.buffer_samples, 100);
}

// An event at the run's last planning task and a fault on its last cycle still take place, so they
// load (one a moment later is refused: load_test.cpp).
TEST_F(ScenarioValues, EntriesOnTheLastCycleThatCanTakeThemLoad) {
  const Scenario s = load_scenario(
      write("late.yaml",
            "path: {paper_case: 5.2-line}\nmax_sim_time_s: 5\n"
            "events: [{at_s: 4.98, stop: true}]\nfaults: [{at_s: 4.999, block_joint: 1}]\n"));
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].time, 4.98);
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].time_s, 4.999);
}

// A lost cycle on the run's last cycle and a frame at its last row (or half a cycle after it,
// which still shows that row) load (one a moment later is refused: load_test.cpp).
TEST_F(ScenarioValues, LostCyclesAndFramesAtTheRunsLastCycleLoad) {
  const Scenario s = load_scenario(
      write("late_bus.yaml",
            "path: {paper_case: 5.2-line}\nmax_sim_time_s: 4\nbus: {lost_cycles: [3999]}\n"
            "render: {frame_times_s: [3.999, 3.9995]}\n"));
  EXPECT_EQ(s.bus.lost_cycles, (std::vector<std::uint64_t>{3999}));
  EXPECT_EQ(s.render.frame_times_s, (std::vector<double>{3.999, 3.9995}));
}

// A run of max_sim_time_s = n T has exactly the n cycles t = 0, T, ..., (n - 1) T, though n T / T
// is often not n in doubles (0.3 / 0.001 = 299.99999999999994); in general the cycles are those
// with t + T/2 <= max_sim_time_s.
TEST(RunCycles, ARunOfNPeriodsHasNCycles) {
  Scenario s;
  s.planner.options.period = 0.001;
  s.max_sim_time_s = 0.3;
  EXPECT_EQ(run_cycles(s), 300u);
  std::mt19937 rng(6);
  for (int i = 0; i < 20000; ++i) {
    const int n = std::uniform_int_distribution<int>(1, 600000)(rng);
    s.max_sim_time_s = n / 1000.0;  // as the file's decimal "0.3" reads
    ASSERT_EQ(run_cycles(s), static_cast<std::size_t>(n)) << s.max_sim_time_s;
    s.max_sim_time_s = std::uniform_real_distribution<double>(0, 600)(rng);
    const double cycles = static_cast<double>(run_cycles(s)), T = s.planner.options.period;
    EXPECT_LE((cycles - 1) * T + T / 2, s.max_sim_time_s * (1 + 1e-12));
    EXPECT_GT(cycles * T + T / 2, s.max_sim_time_s * (1 - 1e-12));
  }
  s.max_sim_time_s = 0.0004;
  EXPECT_EQ(run_cycles(s), 0u);
}

TEST_F(ScenarioValues, RelativeFilesAreResolvedFromTheScenariosFolder) {
  write("x.csv",
        "# the planner's "
        "input\nt,q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0,0\n0.5,0.1,0,0,0,0,-0.1\n1,0.2,0,0,0,0,-0.2\n");
  const std::string file =
      write("sub/s.yaml", "model: ../../models/robot6.xml\npath:\n  joints: {csv: ../x.csv}\n");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.path.source, PathConfig::Source::Joints);
  EXPECT_EQ(s.path.joint_csv, root() + "/scenarios/x.csv");
  EXPECT_EQ(s.model_file, root() + "/models/robot6.xml");
  ASSERT_EQ(s.path.joints.positions.size(), 3u);
  EXPECT_EQ(s.path.joints.positions[1], (Eigen::VectorXd(6) << 0.1, 0, 0, 0, 0, -0.1).finished());
  EXPECT_EQ(s.path.joints.times, (std::vector<double>{0, 0.5, 1}));
}

TEST_F(ScenarioValues, AScenarioGivenByARelativeNameStillHoldsAbsolutePaths) {
  write("rel.yaml", "path: {paper_case: 5.2-line}\n");
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(root());
  const Scenario s = load_scenario("scenarios/rel.yaml");
  std::filesystem::current_path(previous);
  EXPECT_EQ(s.file, root() + "/scenarios/rel.yaml");
  EXPECT_EQ(s.model_file, root() + "/models/robot6.xml");
}

TEST_F(ScenarioValues, TaskSpacePiecesAreJoinedAndCompleted) {
  const std::string file = write("pieces.yaml", R"(path:
  rough_period_s: 0.004
  ik_seed_rad: [0, 0.1, 0, 0, 0.2, 0]
  pieces:
    - kind: line
      start_mm: [93.59, 214.0, -63.34]
      end_mm: [98.09, 55.47, -537.7]
      orientation: {rpy_rad: [3.0, -0.4, 0.2]}
      speed_mm_s: 1250
      profile: trapezoidal
      accel_mm_s2: 10000
    - kind: arc
      middle_mm: [161.6, 3.531, -407.3]
      end_mm: [245.8, 17.6, -270.1]
      end_orientation: [[-0.8979, 0.0653, 0.4354], [-0.2155, 0.7972, -0.5640], [-0.3839, -0.6002, -0.7017]]
      speed_mm_s: 800
      profile: s_type
      accel_mm_s2: 8000
      jerk_mm_s3: 200000
)");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.path.source, PathConfig::Source::TaskSpace);
  EXPECT_EQ(s.path.rough_period_s, 0.004);
  EXPECT_EQ(s.path.ik_seed, (robot::Vector6d() << 0, 0.1, 0, 0, 0.2, 0).finished());
  ASSERT_EQ(s.path.pieces.size(), 2u);
  const TaskPiece& line = s.path.pieces[0];
  const TaskPiece& arc = s.path.pieces[1];
  EXPECT_EQ(line.kind, TaskPiece::Kind::Line);
  EXPECT_EQ(line.line, 5);
  EXPECT_EQ(line.start, Eigen::Vector3d(93.59, 214.0, -63.34));
  const Eigen::Matrix3d rpy = (Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  EXPECT_TRUE(line.start_orientation.isApprox(rpy, 1e-12));
  EXPECT_EQ(line.end_orientation, line.start_orientation);
  EXPECT_EQ(line.profile, TaskPiece::Profile::Trapezoidal);
  EXPECT_EQ(line.speed_mm_s, 1250);
  EXPECT_EQ(line.accel_mm_s2, 10000);
  EXPECT_EQ(arc.kind, TaskPiece::Kind::Arc);
  EXPECT_EQ(arc.line, 12);
  // Joined: the arc starts where the line ends, turned as the line ends.
  EXPECT_EQ(arc.start, line.end);
  EXPECT_EQ(arc.start_orientation, line.end_orientation);
  EXPECT_EQ(arc.middle, Eigen::Vector3d(161.6, 3.531, -407.3));
  EXPECT_TRUE(arc.end_orientation.isApprox(robot::paper_5_2_orientation(), 1e-12));
  // Not given: the middle orientation is on the way from start to end (the rotation from start
  // to middle and on to end has the same axis and adds up).
  const Eigen::AngleAxisd first(arc.start_orientation.transpose() * arc.middle_orientation);
  const Eigen::AngleAxisd second(arc.middle_orientation.transpose() * arc.end_orientation);
  const Eigen::AngleAxisd whole(arc.start_orientation.transpose() * arc.end_orientation);
  EXPECT_NEAR(first.angle() + second.angle(), whole.angle(), 1e-9);
  EXPECT_GT(first.angle(), 0.1 * whole.angle());
  EXPECT_GT(second.angle(), 0.1 * whole.angle());
  EXPECT_EQ(arc.profile, TaskPiece::Profile::SType);
  EXPECT_EQ(arc.accel_mm_s2, 8000);
  EXPECT_EQ(arc.jerk_mm_s3, 200000);
}

TEST_F(ScenarioValues, RotationRowsAreProjectedOntoTheNearestRotation) {
  const std::string file = write("rounded.yaml", R"(path:
  pieces:
    - kind: line
      start_mm: [93.59, 214.0, -63.34]
      end_mm: [98.09, 55.47, -537.7]
      orientation: [[-0.898, 0.065, 0.435], [-0.216, 0.797, -0.564], [-0.384, -0.600, -0.702]]
      speed_mm_s: 1250
)");
  const Eigen::Matrix3d r = load_scenario(file).path.pieces[0].start_orientation;
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1, 1e-12);
}

}  // namespace
}  // namespace mrtsltp::sim
