// Test helper: runs the streaming planner over a whole polyline, as the CLI does.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "mrtsltp/planner/realtime.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp::planner::testing {

struct PlannedRun {
  std::vector<Eigen::VectorXd> samples;
  std::vector<PlannerStatus> statuses;
  std::int64_t segments = 0;
};

// A real-time command delivered before the sample at `time`.
struct Command {
  enum Kind { Override, Stop, Resume } kind;
  double time;
  double factor = 1;  // for Override
};

// Feeds `points` (feeds[i] for the segment ending at points[i], or unlimited when empty) and
// collects samples until Finished. Fails the current test if it takes more than max_samples.
PlannedRun run_planner(const AxisLimits& limits, const PlannerOptions& options,
                       const std::vector<Eigen::VectorXd>& points,
                       const std::vector<double>& feeds = {}, std::size_t max_samples = 5'000'000,
                       const std::vector<Command>& commands = {});

// The run checked by the independent checker against the limits and the points it was given (a
// run that ends stopped must end at rest on the path instead of at the last position).
CheckResult check_run(const AxisLimits& limits, const PlannerOptions& options,
                      const std::vector<Eigen::VectorXd>& points, const PlannedRun& run);

// Generalized speed by finite differences of the samples.
std::vector<double> speeds(const std::vector<Eigen::VectorXd>& q, double period);

// The samples through an S-filter of `taps` taps per stage, held at the last sample until the
// output has settled there (the last two outputs equal).
std::vector<Eigen::VectorXd> filter_until_settled(const std::vector<Eigen::VectorXd>& samples,
                                                  int taps);

}  // namespace mrtsltp::planner::testing
