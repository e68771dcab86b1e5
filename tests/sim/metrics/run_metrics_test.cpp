// The run's figures from a synthetic record (no physics), so that each one is known exactly: the
// frames the errors are measured in, the planned cycles only for the preset, the torque ratio,
// the contour errors against an intended line, and a threshold on each that passes at its value
// and fails just below it.
#include <gtest/gtest.h>

#include <cmath>

#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/sim/metrics/run_metrics.hpp"

namespace mrtsltp::sim {
namespace {

constexpr double kT = 0.001;

Scenario scenario_without_path() {
  Scenario s;
  s.limits = {Eigen::VectorXd::Constant(6, 4.0), Eigen::VectorXd::Constant(6, 30.0)};
  return s;
}

// The robot moves joint 2 at constant speed w for `moving` rows, then stands for `standing`.
// Preset, command and actual are given offsets (rad on joint 2) to make the frames differ.
RunRecord record(std::size_t moving, std::size_t standing, double w, double command_lag,
                 double actual_lag) {
  RunRecord r;
  const robot::Vector6d start = (robot::Vector6d() << 0, 0.3, -0.5, 0, 0.6, 0).finished();
  for (std::size_t k = 0; k < moving + standing; ++k) {
    const double t = kT * static_cast<double>(k);
    const double s = w * kT * static_cast<double>(std::min(k, moving));
    const double moving_now = k < moving ? 1.0 : 0.0;
    robot::Vector6d p = start;
    p(1) += s;
    robot::Vector6d c = p, a = p;
    c(1) -= command_lag * moving_now;
    a(1) -= (command_lag + actual_lag) * moving_now;
    r.t.push_back(t);
    r.preset.push_back(p);
    r.command.push_back(c);
    r.actual.push_back(a);
    r.load.push_back(a);
    r.torque.push_back(robot::Vector6d::Constant(10.0));
    r.statusword.push_back({});
    r.error_code.push_back({});
    r.following_error.push_back(c - a);
  }
  r.torque_limit = robot::Vector6d::Constant(100.0);
  r.torque[3](2) = -75.0;  // joint 3's largest |torque|: 0.75 of its limit
  r.planned_cycles = r.t.size();
  r.end = RunEnd::Finished;
  r.ended_at_rest = true;
  r.duration_s = r.t.back();
  return r;
}

Eigen::Vector3d tool(const robot::Vector6d& q) {
  return robot::forward_kinematics(robot::paper_robot(), q).translation();
}

TEST(RunMetrics, EachFrameComparesItsOwnPair) {
  const RunRecord r = record(200, 100, 1.0, 0.002, 0.0005);
  const RunMetrics m = evaluate(scenario_without_path(), r);
  EXPECT_NEAR(m.max_joint_error_overall_rad, 0.0005, 1e-12) << "drive frame: command - actual";
  EXPECT_NEAR(m.max_joint_error_rad(1), 0.0005, 1e-12);
  EXPECT_EQ(m.max_joint_error_rad(0), 0.0);
  EXPECT_NEAR(m.max_controller_frame_joint_error_overall_rad, 0.0025, 1e-12)
      << "controller frame: preset - actual";
  EXPECT_NEAR(m.max_controller_frame_joint_error_rad(1), 0.0025, 1e-12);
  double cartesian = 0, controller = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    cartesian = std::max(cartesian, (tool(r.actual[k]) - tool(r.command[k])).norm());
    controller = std::max(controller, (tool(r.actual[k]) - tool(r.preset[k])).norm());
  }
  EXPECT_DOUBLE_EQ(m.max_cartesian_error_mm, cartesian);
  EXPECT_DOUBLE_EQ(m.max_controller_frame_cartesian_error_mm, controller);
  EXPECT_DOUBLE_EQ(m.max_load_side_cartesian_error_mm, cartesian) << "rigid: load = encoder";
  EXPECT_GT(controller, cartesian);
  EXPECT_DOUBLE_EQ(m.max_torque_ratio(2), 0.75);
  EXPECT_DOUBLE_EQ(m.max_torque_ratio(0), 0.1);
  EXPECT_NEAR(m.max_velocity_ratio(1), 0.25, 1e-9);  // 1 rad/s of 4
  EXPECT_TRUE(std::isnan(m.max_contour_error_mm)) << "no intended path";
  EXPECT_TRUE(std::isnan(m.max_preset_contour_error_mm));
  // The actual jumps onto the demand when the motion stops: the tool moves by the lag's worth.
  const double jump = (tool(r.actual[199]) - tool(r.actual[200])).norm();
  EXPECT_NEAR(m.residual_vibration_mm, 0, 1e-12) << "the tool is in the band from the rest on";
  EXPECT_GT(jump, 0);
}

TEST(RunMetrics, TheLoadSideIsMeasuredWhereTheRecordHasIt) {
  RunRecord r = record(200, 100, 1.0, 0.0, 0.0);
  for (robot::Vector6d& q : r.load) q(2) += 0.001;  // a compliant link lagging the motor
  const RunMetrics m = evaluate(scenario_without_path(), r);
  EXPECT_EQ(m.max_cartesian_error_mm, 0.0);
  EXPECT_GT(m.max_load_side_cartesian_error_mm, 0.1);
}

TEST(RunMetrics, ThePresetsRatiosAreOverThePlannedCyclesOnly) {
  RunRecord r = record(300, 100, 2.0, 0, 0);
  // A fault at row 150: the controller's preset then freezes while the drives brake.
  r.planned_cycles = 151;
  for (std::size_t k = 151; k < r.t.size(); ++k) r.preset[k] = r.preset[150];
  const RunMetrics m = evaluate(scenario_without_path(), r);
  EXPECT_NEAR(m.max_velocity_ratio(1), 0.5, 1e-9);
  EXPECT_LT(m.max_acceleration_ratio(1), 1e-6) << "the freeze is no acceleration of the plan";
  EXPECT_NEAR(m.max_controller_frame_joint_error_overall_rad, 0, 1e-12)
      << "the frozen preset is not compared with the braking actual";
  r.planned_cycles = r.t.size();
  EXPECT_GT(evaluate(scenario_without_path(), r).max_acceleration_ratio(1), 10)
      << "counted over the freeze, the step would be a huge acceleration";
}

// The preset's ratios are taken less the finite differences' rounding (run_metrics.cpp): an
// acceleration of exactly A_max from 2 rad reads at most 1, and one a ten-millionth above shows.
TEST(RunMetrics, ThePresetsRatiosShowAnExcessAboveTheirRounding) {
  for (const double factor : {1.0, 1 + 1e-7}) {
    RunRecord r = record(101, 0, 0, 0, 0);
    for (std::size_t k = 0; k < r.preset.size(); ++k) {
      const double t = kT * static_cast<double>(k);
      r.preset[k](1) = 2 + 0.5 * 30.0 * factor * t * t;  // joint 2 at factor x A_max, to 3 rad/s
    }
    const double ratio = evaluate(scenario_without_path(), r).max_acceleration_ratio(1);
    if (factor == 1.0) {
      EXPECT_LE(ratio, 1.0);
      EXPECT_GT(ratio, 1 - 1e-9);
    } else {
      EXPECT_GT(ratio, 1 + 5e-8);
    }
  }
}

TEST(RunMetrics, ContourErrorsAreDistancesFromTheIntendedLine) {
  RunRecord r = record(200, 50, 1.0, 0.0, 0.001);
  // The intended path: a joint-space input whose polyline is the preset's own path, so the
  // preset's contour error is that of the chords (below their tolerance) and the tool's is the
  // distance of the lagging tool from the path.
  Scenario s = scenario_without_path();
  s.path.source = PathConfig::Source::Joints;
  s.path.joints.positions = {Eigen::VectorXd(r.preset.front()), Eigen::VectorXd(r.preset.back())};
  const RunMetrics m = evaluate(s, r);
  EXPECT_LT(m.max_preset_contour_error_mm, 1e-3);
  EXPECT_GT(m.max_contour_error_mm, 0);
  EXPECT_LE(m.max_contour_error_mm, m.max_cartesian_error_mm + 1e-3)
      << "the distance from the path is at most the distance from the demand on it";
}

// Every threshold passes at its figure and fails just below it.
TEST(RunMetrics, EveryThresholdCanFail) {
  RunRecord r = record(200, 100, 1.0, 0.002, 0.0005);
  for (std::size_t k = 200; k < 240; ++k)  // the tool rings after the rest
    r.load[k](1) += 0.0001 * std::cos(0.3 * static_cast<double>(k)) * std::exp(-0.1 * (k - 200.0));
  r.duration_s = 0.25;
  Scenario s = scenario_without_path();
  s.path.source = PathConfig::Source::Joints;
  s.path.joints.positions = {Eigen::VectorXd(r.preset.front()), Eigen::VectorXd(r.preset.back())};
  const RunMetrics m = evaluate(s, r);
  ASSERT_GT(m.residual_vibration_mm, 0);
  ASSERT_GT(m.settling_time_s, 0);
  EXPECT_EQ(m.demand_rest_s, r.t[200]) << "the demand stops at row 200";
  using Limit = std::optional<double> Thresholds::*;
  const std::pair<Limit, double> cases[] = {
      {&Thresholds::max_joint_error_rad, m.max_joint_error_overall_rad},
      {&Thresholds::max_cartesian_error_mm, m.max_cartesian_error_mm},
      {&Thresholds::max_controller_frame_joint_error_rad,
       m.max_controller_frame_joint_error_overall_rad},
      {&Thresholds::max_controller_frame_cartesian_error_mm,
       m.max_controller_frame_cartesian_error_mm},
      {&Thresholds::max_load_side_cartesian_error_mm, m.max_load_side_cartesian_error_mm},
      {&Thresholds::max_preset_contour_error_mm, m.max_preset_contour_error_mm},
      {&Thresholds::max_contour_error_mm, m.max_contour_error_mm},
      {&Thresholds::max_torque_ratio, m.max_torque_ratio.maxCoeff()},
      {&Thresholds::max_vel_ratio, m.max_velocity_ratio.maxCoeff()},
      {&Thresholds::max_acc_ratio, m.max_acceleration_ratio.maxCoeff()},
      {&Thresholds::max_residual_vibration_mm, m.residual_vibration_mm},
      {&Thresholds::max_settling_time_s, m.settling_time_s},
      {&Thresholds::max_duration_s, r.duration_s},
  };
  for (const auto& [limit, value] : cases) {
    ASSERT_GT(value, 0);
    Scenario at = s;
    at.thresholds.*limit = value;
    EXPECT_TRUE(evaluate(at, r).passed) << value;
    at.thresholds.*limit = value * (1 - 1e-9);
    const RunMetrics failed = evaluate(at, r);
    EXPECT_FALSE(failed.passed) << value;
    ASSERT_EQ(failed.thresholds.size(), 3u);  // the limit, expected_fault, must_end_at_rest
    EXPECT_FALSE(failed.thresholds[0].passed) << failed.thresholds[0].name;
    // "V unit > L unit": 1e-9 relative apart, the two must not read alike ("1 > 1").
    const std::string& detail = failed.thresholds[0].detail;
    const std::size_t gt = detail.find(" > ");
    ASSERT_NE(gt, std::string::npos) << detail;
    const std::string shown_value = detail.substr(0, detail.find(' '));
    const std::string shown_limit = detail.substr(gt + 3, detail.find(' ', gt + 3) - (gt + 3));
    EXPECT_NE(shown_value, shown_limit) << detail;
  }
}

TEST(RunMetrics, AFigureTheRunCannotGiveFailsItsThreshold) {
  RunRecord r = record(200, 100, 1.0, 0, 0);
  Scenario s = scenario_without_path();
  s.thresholds.max_contour_error_mm = 1.0;  // no intended path
  const RunMetrics m = evaluate(s, r);
  EXPECT_FALSE(m.passed);
  EXPECT_NE(m.thresholds[0].detail.find("not measured"), std::string::npos);
}

// A run that ended before its first cycle (an error while starting) has no figure: each is NaN,
// "not measured", and fails its threshold however wide, where the 0 it starts from would pass.
// Its record's duration is not measured either (simulate leaves it NaN).
TEST(RunMetrics, ARunWithoutACycleMeasuredNothing) {
  RunRecord r;
  EXPECT_TRUE(std::isnan(r.duration_s));
  EXPECT_TRUE(r.torque_limit.array().isNaN().all()) << "not read from a drive";
  r.end = RunEnd::Error;
  r.error = "the EtherCAT slaves did not reach Op";
  Scenario s = scenario_without_path();
  s.path.source = PathConfig::Source::Joints;
  s.path.joints.positions = {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Constant(6, 0.1)};
  for (auto limit :
       {&Thresholds::max_joint_error_rad, &Thresholds::max_cartesian_error_mm,
        &Thresholds::max_controller_frame_joint_error_rad,
        &Thresholds::max_controller_frame_cartesian_error_mm,
        &Thresholds::max_load_side_cartesian_error_mm, &Thresholds::max_preset_contour_error_mm,
        &Thresholds::max_contour_error_mm, &Thresholds::max_torque_ratio,
        &Thresholds::max_vel_ratio, &Thresholds::max_acc_ratio, &Thresholds::max_duration_s})
    s.thresholds.*limit = 1e9;
  const RunMetrics m = evaluate(s, r);
  for (const robot::Vector6d& v :
       {m.max_joint_error_rad, m.max_controller_frame_joint_error_rad, m.max_torque_ratio,
        m.max_velocity_ratio, m.max_acceleration_ratio})
    EXPECT_TRUE(v.array().isNaN().all()) << v.transpose();
  for (double x :
       {m.max_joint_error_overall_rad, m.max_cartesian_error_mm,
        m.max_controller_frame_joint_error_overall_rad, m.max_controller_frame_cartesian_error_mm,
        m.max_load_side_cartesian_error_mm, m.max_preset_contour_error_mm, m.max_contour_error_mm,
        m.settling_time_s, m.residual_vibration_mm, m.demand_rest_s})
    EXPECT_TRUE(std::isnan(x)) << x;
  EXPECT_FALSE(m.passed);
  ASSERT_EQ(m.thresholds.size(), 14u);  // the eleven limits, expected_fault, completes, at rest
  for (std::size_t i = 0; i < 11; ++i) {
    EXPECT_FALSE(m.thresholds[i].passed) << m.thresholds[i].name;
    EXPECT_EQ(m.thresholds[i].detail.rfind("not measured in this run (", 0), 0u)
        << m.thresholds[i].detail;
  }
  EXPECT_EQ(m.thresholds.back().name, "must_end_at_rest");
  EXPECT_FALSE(m.thresholds.back().passed);
  EXPECT_EQ(m.thresholds.back().detail,
            "not measured: the run ended (error) before its first cycle");
}

TEST(RunMetrics, MustEndAtRestFailsARunStillMovingAndCanBeTurnedOff) {
  RunRecord r = record(200, 100, 1.0, 0, 0);
  Scenario s = scenario_without_path();
  EXPECT_TRUE(evaluate(s, r).passed);
  r.ended_at_rest = false;
  r.end = RunEnd::Fault;
  s.thresholds.expected_fault = FaultKind::FollowingError;
  r.faults.push_back({0.1, 2, 0x8611, FaultKind::FollowingError});
  const RunMetrics m = evaluate(s, r);
  EXPECT_FALSE(m.passed);
  EXPECT_EQ(m.thresholds.back().name, "must_end_at_rest");
  EXPECT_FALSE(m.thresholds.back().passed);
  EXPECT_TRUE(std::isnan(m.settling_time_s)) << "no rest: nothing settled";
  EXPECT_TRUE(std::isnan(m.demand_rest_s));
  s.thresholds.must_end_at_rest = false;
  EXPECT_TRUE(evaluate(s, r).passed);
}

}  // namespace
}  // namespace mrtsltp::sim
