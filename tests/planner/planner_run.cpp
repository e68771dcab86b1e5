#include "planner_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/s_filter.hpp"

namespace mrtsltp::planner::testing {

PlannedRun run_planner(const AxisLimits& limits, const PlannerOptions& options,
                       const std::vector<Eigen::VectorXd>& points, const std::vector<double>& feeds,
                       std::size_t max_samples, const std::vector<Command>& commands) {
  PlannedRun run;
  RealtimePlanner planner(limits, options, points.front());
  Waypoints waypoints{points, {}, {}};
  if (!feeds.empty())
    waypoints.feeds.assign(feeds.begin() + 1, feeds.end());  // the segment starting at each point
  WaypointSource source(waypoints);
  Eigen::VectorXd q(limits.axes());
  std::vector<bool> delivered(commands.size(), false);
  while (run.samples.size() < max_samples) {
    fill_window(planner, source);
    // Each command once, before the first sample at or after its time (within half a period), as
    // CommandSchedule delivers them: a command at t = 0 or within the first period acts at once.
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const Command& c = commands[i];
      if (delivered[i] || c.time > planner.next_sample_time() + 0.5 * options.period) continue;
      delivered[i] = true;
      if (c.kind == Command::Override) planner.set_feed_override(c.factor);
      if (c.kind == Command::Stop) planner.stop();
      if (c.kind == Command::Resume) planner.resume();
    }
    const PlannerStatus status = planner.next_sample(q);
    run.samples.push_back(q);
    run.statuses.push_back(status);
    if (status == PlannerStatus::Finished) break;
    if (status == PlannerStatus::Stopped && !planner.stop_requested()) {
      ADD_FAILURE() << "stopped without a stop at t = " << planner.next_sample_time();
      break;
    }
    if (status == PlannerStatus::Stopped && run.samples.size() >= 2 &&
        run.samples.back() == run.samples[run.samples.size() - 2]) {
      bool resume_ahead = false;
      for (std::size_t i = 0; i < commands.size(); ++i)
        resume_ahead |= commands[i].kind == Command::Resume && !delivered[i];
      if (!resume_ahead) break;  // stopped for good: the run ends at rest where it stopped
    }
    // Starved is legitimate when the window's k segments were all used up within one period
    // (tiny segments): the planner then waits at rest for the positions it had no room for.
    if (status == PlannerStatus::Starved && source.exhausted()) {
      ADD_FAILURE() << "planner starved although every position was available";
      break;
    }
  }
  EXPECT_LT(run.samples.size(), max_samples) << "the planner did not finish";
  run.segments = planner.segments_appended();
  return run;
}

CheckResult check_run(const AxisLimits& limits, const PlannerOptions& options,
                      const std::vector<Eigen::VectorXd>& points, const PlannedRun& run) {
  CheckInput in;
  in.polyline = distinct_points(points);
  in.max_velocity = limits.max_velocity;
  in.max_acceleration = limits.max_acceleration;
  in.period = options.period;
  in.corner_tolerance = options.corner_tolerance;
  in.ends_stopped = run.statuses.back() == PlannerStatus::Stopped;
  return check_trajectory(in, run.samples);
}

std::vector<double> speeds(const std::vector<Eigen::VectorXd>& q, double period) {
  std::vector<double> v;
  for (std::size_t k = 1; k < q.size(); ++k) v.push_back((q[k] - q[k - 1]).norm() / period);
  return v;
}

std::vector<Eigen::VectorXd> filter_until_settled(const std::vector<Eigen::VectorXd>& samples,
                                                  int taps) {
  SFilter filter(taps, samples.front());
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd y(samples.front().size());
  for (const auto& q : samples) {
    filter.push(q, y);
    out.push_back(y);
  }
  while (!filter.settled() || out.back() != out[out.size() - 2]) {
    filter.push(samples.back(), y);
    out.push_back(y);
  }
  return out;
}

}  // namespace mrtsltp::planner::testing
