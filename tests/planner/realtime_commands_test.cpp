// Real-time commands of the streaming planner (sections 3.1 and 3.2, and resume): random feed
// overrides, stops and resumes at random times on random polylines keep every invariant; the
// stopping distance is v^2 / (2 A); velocity tuning as in the paper's section 4.3 has its shape.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "command_case.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "planner_run.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp::planner {
namespace {

using testing::check_run;
using testing::Command;
using testing::speeds;

TEST(RealtimeCommands, RandomOverridesStopsAndResumesKeepEveryInvariant) {
  // Seeds 1..800 here; the soak (scripts/soak.sh) draws the same kind of case from other seeds.
  for (std::uint64_t seed = 1; seed <= 800; ++seed) {
    for (const Blend blend : testing::kBlends) {
      const std::string failure = testing::first_failure(testing::random_command_case(seed, blend));
      ASSERT_EQ(failure, "") << "seed " << seed << ", blend " << blend_name(blend);
    }
  }
}

TEST(RealtimeCommands, SoakSeed1012224CommandLateInBrakingToTheWindowEnd) {
  // The soak's first defect: at k = 1 an override 0.09 ms before the end of a segment re-planned
  // its braking from a remaining length a fraction of an ulp short of v^2 / (2 A); the forward step
  // took that for a real deficit and ended the segment at 2e-8 instead of at rest, and the
  // reversal after it started from rest: axis 1 exceeded A_max by 1.6e-6 relative at sample 495.
  for (const Blend blend : testing::kBlends) {
    const testing::CommandCase c = testing::random_command_case(1'012'224, blend);
    ASSERT_EQ(c.options.lookahead, 1);
    EXPECT_EQ(testing::first_failure(c), "") << blend_name(blend);
  }
}

TEST(RealtimeCommands, SoakSeed1019604AFilteredReversalInsideTheZoneOfTheCornerBefore) {
  // The checker's walk, not the planner: see TrajectoryCheck.AReversalCutInsideTheZone...
  for (const Blend blend : testing::kBlends)
    EXPECT_EQ(testing::first_failure(testing::random_command_case(1'019'604, blend)), "");
}

TEST(RealtimeCommands, CommandsInTheLastPeriodsOfBrakingToRestKeepEveryInvariant) {
  // The class of the case above: with k = 1 every segment ends at rest (the window's end), and a
  // command in the last periods of braking re-plans from a speed so low that a rounding error in
  // the remaining length is, squared, comparable to it. Random polylines of 1 to 6 axes (reversals,
  // general turns, tiny segments); each re-issues the override (a factor of 1 re-plans without
  // changing the timing) 0 to 3 periods and a random fraction of one before every rest of the run
  // without commands, and the run must keep every invariant.
  std::uniform_real_distribution<double> u(0, 1);
  int late_commands = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    std::mt19937_64 rng(seed);
    const int n = 1 + static_cast<int>(seed % 6);
    const AxisLimits limits{Eigen::VectorXd::Constant(n, 1 + 3 * u(rng)),
                            Eigen::VectorXd::Constant(n, 5 + 40 * u(rng))};
    PlannerOptions options;
    options.lookahead = 1;
    std::vector<Eigen::VectorXd> points{Eigen::VectorXd::Zero(n)};
    for (int i = 0; i < 10; ++i) {
      const double kind = u(rng);
      Eigen::VectorXd step = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng) - 0.5; });
      if (kind < 0.3 && points.size() > 1)
        points.push_back(points[points.size() - 2]);  // reversal
      else
        points.push_back(points.back() + (kind < 0.4 ? 1e-3 : 1.0) * step);
    }
    const double period = options.period;
    const auto free_run = testing::run_planner(limits, options, points);
    const std::vector<double> v = speeds(free_run.samples, period);
    std::vector<Command> commands;
    const double slow = limits.max_acceleration.minCoeff() * period;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      if (!(v[k] <= v[k - 1] && v[k] < v[k + 1] && v[k] < slow)) continue;  // a rest near k T
      const double back = std::floor(4 * u(rng)) + u(rng);
      commands.push_back({Command::Override, (static_cast<double>(k) - back) * period, 1.0});
    }
    late_commands += static_cast<int>(commands.size());
    const auto run = testing::run_planner(limits, options, points, {}, 5'000'000, commands);
    const auto result = check_run(limits, options, points, run);
    ASSERT_TRUE(result.failures.empty()) << "seed " << seed << ": " << result.failures.front();
  }
  EXPECT_GT(late_commands, 1500) << "most segments must get a late command";
}

TEST(RealtimeCommands, StopBeforeTheFirstMotionHoldsTheFirstPosition) {
  // A stop at t = 0 or within the first half period arrives before any motion: every sample is
  // the first position (never the end of the look-ahead window), and a resume plans the whole path.
  const AxisLimits limits{Eigen::Vector2d(2, 3), Eigen::Vector2d(10, 20)};
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < 12; ++i) points.push_back(Eigen::Vector2d(0.3 * i, i % 2 ? 0.2 : -0.1));
  PlannerOptions options;
  options.lookahead = 4;
  const auto free_run = testing::run_planner(limits, options, points);
  for (double stop_time : {0.0, 0.0002, 0.0005}) {
    const auto held =
        testing::run_planner(limits, options, points, {}, 5'000'000, {{Command::Stop, stop_time}});
    ASSERT_GE(held.samples.size(), 2u);
    for (const auto& q : held.samples) ASSERT_EQ(q, points.front()) << "stop at " << stop_time;
    EXPECT_EQ(held.statuses.back(), PlannerStatus::Stopped);

    const auto resumed =
        testing::run_planner(limits, options, points, {}, 5'000'000,
                             {{Command::Stop, stop_time}, {Command::Resume, 0.25}});
    const auto result = check_run(limits, options, points, resumed);
    ASSERT_TRUE(result.failures.empty())
        << "stop at " << stop_time << ": " << result.failures.front();
    EXPECT_EQ(resumed.samples.back(), points.back());
    for (std::size_t k = 0; k < 250; ++k) ASSERT_EQ(resumed.samples[k], points.front()) << k;
    // Held for 250 samples, then the same motion as without the stop.
    EXPECT_EQ(resumed.samples.size(), free_run.samples.size() + 250);
  }
}

TEST(RealtimeCommands, StoppingDistanceOnAStraightSegmentIsVSquaredOverTwoA) {
  // Cruising at V_max along a long segment: a stop brakes at A_max,i at once.
  const AxisLimits limits{Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(5.0, 10.0)};
  const Eigen::Vector2d end(6, 8);  // R = (0.6, 0.8): V = min(1/0.6, 2/0.8) = 1.667, A = 8.333
  const double v = 1 / 0.6, a = 5 / 0.6;
  const double stop_time = 2.0;
  const auto run = testing::run_planner(limits, PlannerOptions{}, {Eigen::Vector2d(0, 0), end}, {},
                                        5'000'000, {{Command::Stop, stop_time}});
  const std::size_t k = static_cast<std::size_t>(std::lround(stop_time / 1e-3));
  const double at_command = run.samples[k].norm();
  ASSERT_EQ(run.statuses.back(), PlannerStatus::Stopped);
  const double distance = run.samples.back().norm() - at_command;
  EXPECT_NEAR(distance, v * v / (2 * a), v * 1e-3) << "3.2: L' = v_s^2 / (2 A_m)";
  EXPECT_LT(run.samples.back().norm(), end.norm());
  // Stopped on the segment.
  EXPECT_NEAR(run.samples.back()[0] * 0.8 - run.samples.back()[1] * 0.6, 0, 1e-12);
}

TEST(RealtimeCommands, StopAcrossCornersWhenOneSegmentIsNotEnough) {
  // Short segments at speed: braking must continue through several corners, on the path.
  const AxisLimits limits{Eigen::Vector2d(3, 3), Eigen::Vector2d(4, 4)};
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < 40; ++i) points.push_back(Eigen::Vector2d(0.1 * i, 0.02 * (i % 2)));
  testing::PlannedRun free_run = testing::run_planner(limits, PlannerOptions{}, points);
  const double stop_time = 0.5 * free_run.samples.size() * 1e-3;
  const auto run = testing::run_planner(limits, PlannerOptions{}, points, {}, 5'000'000,
                                        {{Command::Stop, stop_time}});
  ASSERT_EQ(run.statuses.back(), PlannerStatus::Stopped);
  const auto result = check_run(limits, PlannerOptions{}, points, run);
  EXPECT_TRUE(result.failures.empty()) << result.failures.front();
  const std::size_t k = static_cast<std::size_t>(stop_time / 1e-3);
  EXPECT_GT(run.samples.back()[0] - run.samples[k][0], 0.1)
      << "the stop spans more than one segment";
}

TEST(RealtimeCommands, ResumeReachesTheSameEnd) {
  const AxisLimits limits{Eigen::Vector3d(2, 2, 2), Eigen::Vector3d(20, 20, 20)};
  const std::vector<Eigen::VectorXd> points{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                            Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 1, 1)};
  const auto run = testing::run_planner(limits, PlannerOptions{}, points, {}, 5'000'000,
                                        {{Command::Stop, 0.6}, {Command::Resume, 1.5}});
  EXPECT_EQ(run.statuses.back(), PlannerStatus::Finished);
  EXPECT_EQ(run.samples.back(), points.back());
  EXPECT_TRUE(check_run(limits, PlannerOptions{}, points, run).failures.empty());
  int stopped = 0;
  for (auto s : run.statuses) stopped += s == PlannerStatus::Stopped;
  EXPECT_GT(stopped, 500) << "held at rest between stop and resume";
}

TEST(RealtimeCommands, PaperVelocityTuningCaseHasItsShape) {
  // Section 4.3: reduce to 1/10 at 400 ms, then x10 at 1500 ms; look-ahead 100, 1 ms. On a long
  // straight 6-axis path at its feed: the speed falls to 1/10 as fast as A allows, holds, and
  // comes back to the feed.
  const AxisLimits limits{Eigen::VectorXd::Constant(6, 4.0), Eigen::VectorXd::Constant(6, 30.0)};
  std::vector<Eigen::VectorXd> points;
  const Eigen::VectorXd dir = Eigen::VectorXd::LinSpaced(6, 1, 2).normalized();
  for (int i = 0; i <= 200; ++i) points.push_back(dir * (0.03 * i));
  std::vector<double> feeds(points.size(), 1.5);
  const auto run =
      testing::run_planner(limits, PlannerOptions{}, points, feeds, 5'000'000,
                           {{Command::Override, 0.4, 0.1}, {Command::Override, 1.5, 1.0}});
  const auto v = speeds(run.samples, 1e-3);
  const double a = 30 / dir.maxCoeff();
  EXPECT_NEAR(v[390], 1.5, 1e-6);
  // Braking from 1.5 to 0.15 takes 1.35 / A; the speed then holds at 0.15 until 1.5 s.
  const std::size_t settled = 400 + static_cast<std::size_t>(std::ceil(1.35 / a * 1000)) + 2;
  EXPECT_NEAR(v[settled], 0.15, 1e-6);
  EXPECT_NEAR(v[1490], 0.15, 1e-6);
  EXPECT_LT(v[401], 1.5) << "the first sample after the command already brakes";
  const std::size_t back = 1500 + static_cast<std::size_t>(std::ceil(1.35 / a * 1000)) + 2;
  EXPECT_NEAR(v[back], 1.5, 1e-6);
  EXPECT_TRUE(check_run(limits, PlannerOptions{}, points, run).failures.empty());
}

TEST(RealtimeCommands, CommandLatencyIsOnePeriodInAStraightPart) {
  const AxisLimits limits{Eigen::Vector2d(1, 1), Eigen::Vector2d(10, 10)};
  RealtimePlanner planner(limits, PlannerOptions{}, Eigen::Vector2d(0, 0));
  planner.append(Eigen::Vector2d(5, 0));
  planner.finish();
  Eigen::VectorXd q(2);
  for (int k = 0; k < 1000; ++k) planner.next_sample(q);
  EXPECT_TRUE(std::isnan(planner.last_command_effect_time()));
  planner.set_feed_override(0.5);
  const double commanded = planner.next_sample_time();
  planner.next_sample(q);
  EXPECT_DOUBLE_EQ(planner.last_command_effect_time(), commanded);
  EXPECT_THROW(planner.set_feed_override(0), std::invalid_argument);
  EXPECT_THROW(planner.set_feed_override(NAN), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::planner

namespace mrtsltp::planner {
namespace {

TEST(RealtimeCommands, StopDuringATransitionBrakesOnItsParabola) {
  // A 45-degree turn between long segments, taken fast: its transition lasts tens of samples, and
  // the axis its lateral acceleration saturates moves the way that acceleration points, so
  // braking frees that axis instead of overloading it. A stop arriving in the middle of it brakes
  // along the parabola (time-scaled) instead of waiting for its end, on the path and within the
  // limits. (At a symmetric 90-degree corner both axes are saturated and one of them opposes any
  // braking until the transition ends: there the limits do not allow it earlier.)
  const AxisLimits limits{Eigen::Vector2d(2, 2), Eigen::Vector2d(10, 10)};
  const std::vector<Eigen::VectorXd> points{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                            Eigen::Vector2d(2, 1)};
  const auto free_run = testing::run_planner(limits, PlannerOptions{}, points);
  // The samples off both segments are the transition's.
  std::vector<std::size_t> inside;
  for (std::size_t k = 0; k < free_run.samples.size(); ++k) {
    const Eigen::VectorXd& q = free_run.samples[k];
    if (q[1] > 1e-9 && std::abs(q[1] - (q[0] - 1)) > 1e-9) inside.push_back(k);
  }
  ASSERT_GT(inside.size(), 40u) << "the transition must be long enough to test";
  const std::size_t at = inside[inside.size() / 2];
  const auto run = testing::run_planner(limits, PlannerOptions{}, points, {}, 5'000'000,
                                        {{Command::Stop, at * 1e-3}});
  EXPECT_EQ(run.statuses.back(), PlannerStatus::Stopped);
  EXPECT_TRUE(check_run(limits, PlannerOptions{}, points, run).failures.empty());
  const auto v_free = speeds(free_run.samples, 1e-3), v_stop = speeds(run.samples, 1e-3);
  bool braked_in_transition = false;
  for (std::size_t k = at; k <= inside.back(); ++k)
    braked_in_transition |= v_stop[k] < v_free[k] * 0.99;
  EXPECT_TRUE(braked_in_transition) << "the speed falls before the transition's planned end";
}

}  // namespace
}  // namespace mrtsltp::planner
