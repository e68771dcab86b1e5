// Test helper: a seeded random polyline with a random sequence of real-time commands (feed
// overrides, stops, resumes at any time from t = 0, on and off the sample grid, so also inside
// transitions, while accelerating and while braking), and its check by the independent checker,
// unfiltered and through an S-filter. Shared by the property test (realtime_commands_test.cpp)
// and the soak (soak/planner_soak.cpp, scripts/soak.sh), which draw different seeds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mrtsltp/planner/limits.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "planner_run.hpp"

namespace mrtsltp::planner::testing {

struct CommandCase {
  AxisLimits limits;
  PlannerOptions options;
  std::vector<Eigen::VectorXd> points;
  std::vector<Command> commands;
  int filter_taps = 0;  // > 0: the run is also checked through an S-filter of this many taps
};

// Both blends, for the tests that run each case with each (the seeds draw the same case).
inline constexpr Blend kBlends[] = {Blend::Paper, Blend::Geometric};

// 1 to 6 axes, a fixed window of 1 to 12 segments, a corner tolerance for one seed in four,
// reversals and tiny segments among the points; up to 8 commands, ending resumed; the blend given.
CommandCase random_command_case(std::uint64_t seed, Blend blend);

// The first invariant the planned run (and its S-filtered output) breaks, or "" when all hold.
std::string first_failure(const CommandCase& c);

}  // namespace mrtsltp::planner::testing
