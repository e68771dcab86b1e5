#include "planner_run.hpp"

#include <gtest/gtest.h>

namespace mrtsltp::testing {

PlannedRun run_planner(const AxisLimits& limits, const PlannerOptions& options,
                       const std::vector<Eigen::VectorXd>& points, const std::vector<double>& feeds,
                       std::size_t max_samples) {
  PlannedRun run;
  RealtimePlanner planner(limits, options, points.front());
  std::size_t next = 1;
  Eigen::VectorXd q(limits.axes());
  while (run.samples.size() < max_samples) {
    while (next < points.size() && planner.can_append()) {
      planner.append(points[next], feeds.empty() ? std::numeric_limits<double>::infinity() : feeds[next]);
      if (++next == points.size()) planner.finish();
    }
    if (points.size() == 1) planner.finish();
    const PlannerStatus status = planner.next_sample(q);
    run.samples.push_back(q);
    if (status == PlannerStatus::Finished) break;
    // Starved is legitimate when the window's k segments were all used up within one period
    // (tiny segments): the planner then waits at rest for the positions it had no room for.
    if (status == PlannerStatus::Starved && next == points.size()) {
      ADD_FAILURE() << "planner starved although every position was available";
      break;
    }
  }
  EXPECT_LT(run.samples.size(), max_samples) << "the planner did not finish";
  run.segments = planner.segments_appended();
  return run;
}

}  // namespace mrtsltp::testing
