#include "command_case.hpp"

#include <cmath>
#include <random>

#include "mrtsltp/planner/s_filter.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp::planner::testing {

namespace {

Eigen::VectorXd random_vector(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) v[j] = u(rng);
  return v;
}

}  // namespace

CommandCase random_command_case(std::uint64_t seed, Blend blend) {
  std::uniform_real_distribution<double> u(0, 1);
  std::mt19937_64 rng(seed);
  const int n = 1 + static_cast<int>(seed % 6);
  CommandCase c{AxisLimits{Eigen::VectorXd::Constant(n, 1 + 3 * u(rng)),
                           Eigen::VectorXd::Constant(n, 5 + 40 * u(rng))},
                PlannerOptions{},
                {},
                {},
                seed % 4 == 0 ? 1 + static_cast<int>(seed % 30) : 0};
  c.options.lookahead = 1 + static_cast<int>(seed % 12);
  c.options.blend = blend;
  if (seed % 4 == 0) c.options.corner_tolerance = 0.01;
  c.points.push_back(random_vector(rng, n, 1));
  const int m = 3 + static_cast<int>(u(rng) * 20);
  for (int i = 0; i < m; ++i) {
    const double kind = u(rng);
    if (kind < 0.1 && c.points.size() > 1)
      c.points.push_back(c.points[c.points.size() - 2]);  // reversal
    else if (kind < 0.2)
      c.points.push_back(c.points.back() + random_vector(rng, n, 1e-4));
    else
      c.points.push_back(c.points.back() + random_vector(rng, n, 0.6));
  }
  // Commands at random times from t = 0 (anywhere: before the first motion, within the first
  // period, straight parts, transitions, accelerating, braking), on and off the sample grid.
  double t = 0;
  bool stopped = false;
  for (int k = 0; k < 8; ++k) {
    const double when = u(rng);
    if (k > 0 || when >= 0.4) t += 0.001 * std::floor(600 * u(rng));
    if (when < 0.2 || when >= 0.7) t += 0.001 * u(rng);  // off the grid, sub-period
    const double kind = u(rng);
    if (kind < 0.6) {
      c.commands.push_back({Command::Override, t, std::pow(10.0, -2 + 3 * u(rng))});
    } else if (!stopped) {
      c.commands.push_back({Command::Stop, t});
      stopped = true;
    } else {
      c.commands.push_back({Command::Resume, t});
      stopped = false;
    }
  }
  if (stopped) c.commands.push_back({Command::Resume, t + 0.5});
  return c;
}

std::string first_failure(const CommandCase& c) {
  const PlannedRun run = run_planner(c.limits, c.options, c.points, {}, 5'000'000, c.commands);
  const CheckResult result = check_run(c.limits, c.options, c.points, run);
  if (!result.failures.empty()) return result.failures.front();
  if (c.filter_taps == 0) return "";
  // The S-filter's output through the same commands (its tail included): limits, exact end at
  // rest, and the path within the filter's own corner-cutting bound.
  CheckInput in;
  in.polyline = distinct_points(c.points);
  in.max_velocity = c.limits.max_velocity;
  in.max_acceleration = c.limits.max_acceleration;
  in.corner_tolerance = c.options.corner_tolerance;
  in.extra_deviation =
      s_filter_deviation_bound(c.limits.max_acceleration, c.filter_taps, c.options.period).norm();
  in.ends_stopped = run.statuses.back() == PlannerStatus::Stopped;
  const CheckResult filtered =
      check_trajectory(in, filter_until_settled(run.samples, c.filter_taps));
  return filtered.failures.empty() ? "" : "filtered: " + filtered.failures.front();
}

}  // namespace mrtsltp::planner::testing
