// The whole loop (controller, EtherCAT drives, MuJoCo) on the paper's cases and on injected
// faults: tracking within the documented bounds, the bus delay as a pure shift, a blocked joint
// and a bus outage ending in a controlled stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/metrics/run_metrics.hpp"
#include "mrtsltp/sim/metrics/settling.hpp"
#include "paper_scenario.hpp"

namespace mrtsltp::sim {
namespace {

planner::Waypoints paper_input(const std::string& name) { return robot::paper_joint_path(name); }

// The CSP drive's following error at cruise: the velocity loop's integral takes the velocity error
// to zero, so v = Kp e + k_vff v (docs/ethercat.md, "Servo loops").
double cruise_following_error(const Scenario& s, double v) {
  return (1 - s.drive.servo.velocity_feedforward_gain) * v / s.drive.servo.position_gain_1_s;
}

TEST(Simulation, FastLineFollowsWithTheFeedforwardDeficit) {
  for (const PlantPreset preset : {PlantPreset::Loaded, PlantPreset::PaperBench}) {
    Scenario s = paper_scenario();
    s.plant = plant_preset(preset);
    const RunRecord r = simulate(s, paper_input("5.2-line"));
    ASSERT_EQ(r.end, RunEnd::Finished);
    EXPECT_TRUE(r.faults.empty());
    const RunMetrics m = evaluate(s, r);
    // The fast line reaches V_max = 4 rad/s on an axis: the error is the cruise lag there, plus
    // what the accelerations and the reducers add, well under half of it again.
    const double lag = cruise_following_error(s, 4.0);
    EXPECT_GT(m.max_joint_error_overall_rad, 0.9 * lag) << plant_preset_name(preset);
    EXPECT_LT(m.max_joint_error_overall_rad, 1.5 * lag) << plant_preset_name(preset);
    EXPECT_LE(m.max_velocity_ratio.maxCoeff(), 1 + 1e-6);
    EXPECT_LE(m.max_acceleration_ratio.maxCoeff(), 1 + 1e-3);  // quantisation-free preset
    // What the drives executed has the preset's limits too: no jump at the hand-over after enable
    // (the brakes held the start, so the drives latched it to the count). Encoder quantisation adds
    // up to 4 counts / T^2 = 0.24 rad/s^2 of noise to the second difference.
    for (std::size_t k = 1; k + 1 < r.command.size(); ++k) {
      const robot::Vector6d a = (r.command[k + 1] - 2 * r.command[k] + r.command[k - 1]) / 1e-6;
      ASSERT_LE(a.cwiseAbs().maxCoeff(), 30 + 0.25) << "cycle " << k;
    }
    // The robot ends where the path ends, at rest.
    const Eigen::VectorXd end = paper_input("5.2-line").positions.back();
    // The run ends when every joint is at rest; the servo's integral is still settling the last
    // 1e-4 rad of gravity sag then.
    EXPECT_LT((r.actual.back() - robot::Vector6d(end)).cwiseAbs().maxCoeff(), 2e-4);
  }
}

TEST(Simulation, SlowRunsTrackCloser) {
  const Scenario s = paper_scenario();
  const RunMetrics fast = evaluate(s, simulate(s, paper_input("5.2-arc")));
  const RunMetrics slow = evaluate(s, simulate(s, paper_input("5.2-arc-slow")));
  // The lag scales with the speed: the slow arc is about 5 times slower.
  EXPECT_LT(slow.max_joint_error_overall_rad, 0.6 * fast.max_joint_error_overall_rad);
  EXPECT_LT(slow.max_cartesian_error_mm, 0.6 * fast.max_cartesian_error_mm);
}

TEST(Simulation, BusDelayIsAPureShiftOfNCycles) {
  for (std::uint32_t delay : {0u, 1u, 3u}) {
    Scenario s = paper_scenario();
    s.bus.output_delay_cycles = delay;
    const RunRecord r = simulate(s, paper_input("5.2-arc"));
    ASSERT_EQ(r.end, RunEnd::Finished) << delay;
    // The drive executes the controller's preset of `delay` cycles earlier, exactly up to the
    // encoder count: an N-cycle delay is an N ms shift and nothing else. Its interpolation adds
    // one cycle: at each SYNC0 its demand is the target of the cycle before.
    const std::size_t shift = delay + 1;
    double worst = 0;
    for (std::size_t k = shift; k < r.t.size(); ++k) {
      worst = std::max(worst, (r.command[k] - r.preset[k - shift]).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-7) << "output delay " << delay;
  }
}

TEST(Simulation, BlockedJointTripsFollowingErrorAndStopsUnderControl) {
  Scenario s = paper_scenario();
  s.faults.push_back({FaultInjection::Kind::BlockJoint, 0.2, 1, 0});
  s.thresholds.expected_fault = FaultKind::FollowingError;
  const RunRecord r = simulate(s, paper_input("5.2-line"));
  ASSERT_FALSE(r.faults.empty());
  EXPECT_EQ(r.faults.front().axis, 1);
  EXPECT_EQ(r.faults.front().kind, FaultKind::FollowingError);
  EXPECT_EQ(r.faults.front().code, 0x8611);
  EXPECT_GT(r.faults.front().time_s, 0.2);
  EXPECT_LT(r.faults.front().time_s, 0.3);
  EXPECT_EQ(r.end, RunEnd::Fault);
  EXPECT_TRUE(evaluate(s, r).passed);
}

TEST(Simulation, BusOutageBeyondTheWatchdogFaultsAndShorterDoesNot) {
  Scenario s = paper_scenario();
  s.faults.push_back({FaultInjection::Kind::LoseFrames, 0.3, 0, 0.003});  // 3 frames: tolerated
  const RunRecord ok = simulate(s, paper_input("5.2-arc"));
  EXPECT_EQ(ok.end, RunEnd::Finished);
  EXPECT_TRUE(ok.faults.empty());
  EXPECT_GE(ok.lost_frames, 3u);
  s.faults.back().duration_s = 0.010;  // 10 frames: the watchdog (3 missed) trips
  const RunRecord cut = simulate(s, paper_input("5.2-arc"));
  ASSERT_FALSE(cut.faults.empty());
  EXPECT_EQ(cut.faults.front().kind, FaultKind::Watchdog);
  EXPECT_EQ(cut.end, RunEnd::Fault);
}

// The last row in which the preset moved.
std::size_t preset_end_row(const RunRecord& r) {
  std::size_t last = 0;
  for (std::size_t k = 1; k < r.preset.size(); ++k)
    if (r.preset[k] != r.preset[k - 1]) last = k;
  return last;
}

// duration_s is the arrival at standstill, not the end of the preset (docs/run-output.md,
// "Duration and the S-filter"). Two moving averages of m taps end their output exactly 2 (m - 1)
// samples after their input, so the S-filter lengthens the preset by that; it also removes the
// acceleration steps that make the arm ring after it, and on this arc the shorter ringing more than
// pays for the longer preset: more taps, shorter duration.
TEST(Simulation, TheSFilterLengthensThePresetYetTheArmComesToRestSooner) {
  Scenario s = paper_scenario();
  s.planner.filter_taps = 0;
  const RunRecord unfiltered = simulate(s, paper_input("5.2-arc"));
  ASSERT_EQ(unfiltered.end, RunEnd::Finished);
  const std::size_t unfiltered_end = preset_end_row(unfiltered);
  for (const int taps : {1, 3, 10, 25, 40}) {
    s.planner.filter_taps = taps;
    const RunRecord r = simulate(s, paper_input("5.2-arc"));
    ASSERT_EQ(r.end, RunEnd::Finished) << taps;
    EXPECT_EQ(preset_end_row(r), unfiltered_end + 2 * static_cast<std::size_t>(taps - 1)) << taps;
  }
  // The duration is the first of the run's last 20 cycles, each with every motor below the rest
  // speed; the drives' demand stopped for good at the rest row before it.
  const auto standstill_s = [&](const RunRecord& r) {
    EXPECT_DOUBLE_EQ(r.duration_s, r.t[r.t.size() - 20]);
    const RunMetrics m = evaluate(s, r);
    const Settling settled = settling(r.t, r.command, m.load_tcp_mm);
    EXPECT_EQ(m.demand_rest_s, r.t[settled.rest_row]);
    // The command is the preset of output delay + 1 cycles earlier, in whole encoder counts: its
    // last change is at most that many cycles later.
    EXPECT_LE(settled.rest_row, preset_end_row(r) + s.bus.output_delay_cycles + 1);
    return r.duration_s - m.demand_rest_s;
  };
  const int taps = 40;
  s.planner.filter_taps = taps;
  const RunRecord filtered = simulate(s, paper_input("5.2-arc"));
  ASSERT_EQ(filtered.end, RunEnd::Finished);
  // Measured at these limits (A_max 30 rad/s^2): 0.252 s from the rest row to standstill without
  // the filter, 0.108 s with 40 taps; shorter by more than the 78 cycles the preset grew.
  const double preset_growth_s = 2 * (taps - 1) * s.planner.options.period;
  EXPECT_LT(standstill_s(filtered) + preset_growth_s, standstill_s(unfiltered));
  EXPECT_LT(filtered.duration_s, unfiltered.duration_s);
}

// A run cut by max_sim_time_s never reached its end: its duration is the time it ran, a lower
// bound, so that max_duration_s (and a baseline's duration) can fail on it, and the report's
// frames spread over what was simulated.
TEST(Simulation, ARunCutByTheSimulationTimeLastedAtLeastThatLong) {
  Scenario s = paper_scenario();
  s.thresholds.max_duration_s = 0.1;
  for (const double max_sim_time_s : {0.1, 0.25}) {
    s.max_sim_time_s = max_sim_time_s;
    const RunRecord r = simulate(s, paper_input("5.2-arc"));
    ASSERT_EQ(r.end, RunEnd::Timeout);
    EXPECT_FALSE(r.ended_at_rest);
    ASSERT_FALSE(r.t.empty());
    EXPECT_EQ(r.duration_s, r.t.back());
    EXPECT_NEAR(r.duration_s, max_sim_time_s - 1e-3, 1e-12);
    const RunMetrics m = evaluate(s, r);
    const auto duration = std::find_if(m.thresholds.begin(), m.thresholds.end(),
                                       [](const auto& t) { return t.name == "max_duration_s"; });
    ASSERT_NE(duration, m.thresholds.end());
    EXPECT_EQ(duration->passed, max_sim_time_s - 1e-3 <= 0.1) << max_sim_time_s;
  }
}

// Without the S-filter the preset accelerates at exactly A_max; its finite differences in doubles
// differ from that by rounding (1 + 1.4e-11 on this arc), which must not fail max_acc_ratio: 1.
TEST(Simulation, AnUnfilteredPresetAtItsLimitsPassesRatiosOfOne) {
  Scenario s = paper_scenario();
  s.planner.filter_taps = 0;
  s.thresholds.max_acc_ratio = 1.0;
  s.thresholds.max_vel_ratio = 1.0;
  const RunRecord r = simulate(s, paper_input("5.2-arc"));
  ASSERT_EQ(r.end, RunEnd::Finished);
  const RunMetrics m = evaluate(s, r);
  EXPECT_TRUE(m.passed);
  EXPECT_LE(m.max_acceleration_ratio.maxCoeff(), 1.0);
  EXPECT_GT(m.max_acceleration_ratio.maxCoeff(), 1 - 1e-9) << "the planner uses A_max";
  // A limit a millionth below fails: the rounding taken off is far smaller than that.
  s.thresholds.max_acc_ratio = 1 - 1e-6;
  EXPECT_FALSE(evaluate(s, r).passed);
}

TEST(Simulation, WithoutVelocityFeedforwardTheErrorGrows) {
  Scenario s = paper_scenario();
  const double with = evaluate(s, simulate(s, paper_input("5.2-line"))).max_joint_error_overall_rad;
  s.drive.use_velocity_offset = false;
  const double without =
      evaluate(s, simulate(s, paper_input("5.2-line"))).max_joint_error_overall_rad;
  EXPECT_GT(without, 5 * with);
}

}  // namespace
}  // namespace mrtsltp::sim

namespace mrtsltp::sim {
namespace {

TEST(Simulation, PlannerStallIsAnUnderrunEndingInAControlledStop) {
  Scenario s = paper_scenario();
  s.faults.push_back({FaultInjection::Kind::StallPlanner, 0.3, 0, 0.1});
  s.thresholds.expected_fault = FaultKind::Underrun;
  const RunRecord r = simulate(s, paper_input("5.2-line"));
  ASSERT_FALSE(r.faults.empty());
  EXPECT_EQ(r.faults.front().kind, FaultKind::Underrun);
  EXPECT_EQ(r.faults.front().axis, -1);
  // Buffer 3 held 30 to 50 samples when the stall began: it runs dry within 20 to 70 ms.
  EXPECT_GT(r.faults.front().time_s, 0.32);
  EXPECT_LT(r.faults.front().time_s, 0.38);
  EXPECT_EQ(r.end, RunEnd::Fault);
  EXPECT_TRUE(evaluate(s, r).passed);
  // The drives saw the quick stop: statusword of Quick stop active or Switch on disabled after it.
  const std::size_t k = static_cast<std::size_t>(std::lround(r.faults.front().time_s / 1e-3)) + 5;
  EXPECT_NE(r.statusword[k][0] & 0x6F, 0x27) << "no longer Operation enabled";
}

}  // namespace
}  // namespace mrtsltp::sim

namespace mrtsltp::sim {
namespace {

TEST(Simulation, APlantThePhysicsCannotIntegrateEndsTheRunAsAnError) {
  // A wrist reducer too stiff for the wrist without payload: its period, 2 pi sqrt(mu / k) with
  // the reduced inertia mu of about 0.0005 kg m^2, is 0.7 ms against the 0.5 ms step; the explicit
  // spring blows up while the robot still stands braked, before the run's first cycle.
  Scenario s = paper_scenario();
  s.plant.payload_kg = 0;
  s.plant.joint_stiffness_nm_rad[5] = 4e4;
  const RunRecord r = simulate(s, paper_input("5.2-line"));
  EXPECT_EQ(r.end, RunEnd::Error);
  EXPECT_FALSE(r.error_is_defect);
  EXPECT_NE(r.error.find("physics diverged"), std::string::npos) << r.error;
  EXPECT_TRUE(r.t.empty());
  EXPECT_FALSE(evaluate(s, r).passed);
  // The same reducer with the payload's inertia on the wrist is slow enough: the run goes.
  s.plant.payload_kg = 5;
  EXPECT_EQ(simulate(s, paper_input("5.2-line")).end, RunEnd::Finished);
}

}  // namespace
}  // namespace mrtsltp::sim
