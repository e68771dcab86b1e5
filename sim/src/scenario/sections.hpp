// The readers of a scenario file's sections (docs/scenarios.md), one per top-level key. Each takes
// the section's value (absent: the defaults) and returns it validated, or throws ScenarioError at
// the offending field. load_scenario (load.cpp) puts them together.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"
#include "yaml.hpp"

namespace mrtsltp::sim::scenario_detail {

// The longest run a scenario may ask for, s: longer is almost certainly a unit mistake, and the
// recorder keeps every 1 ms cycle in memory.
constexpr double kMaxSimTime = 600;
// The most positions a CSV or task-space path may make (inline joints are bounded by the file's
// size): bounds memory and the time of joint_input.
constexpr std::size_t kMaxPositions = 1'000'000;
// The robot's axes (table 1) and the paper's limits (section 4.3: 4 rad/s and 30 rad/s^2 on all).
constexpr int kAxes = 6;
constexpr double kPaperMaxVelocity = 4;
constexpr double kPaperMaxAcceleration = 30;

// settings.cpp
planner::AxisLimits read_limits(const std::optional<Value>& section);
PlannerConfig read_planner(const std::optional<Value>& section);
ethercat::DriveParameters read_drive(const std::optional<Value>& section);
// read_bus and read_render: `run` is the scenario read so far (max_sim_time_s and planner); lost
// cycles and frames must be within the run's cycles (run_cycles).
ethercat::BusParameters read_bus(const std::optional<Value>& section, const Scenario& run);
Thresholds read_thresholds(const std::optional<Value>& section);
RenderConfig read_render(const std::optional<Value>& section, const Scenario& run);

// plant_section.cpp: the preset (default loaded) with the file's overrides.
PlantParameters read_plant(const std::optional<Value>& section);

// timeline.cpp: sorted by time; each at a time the run reaches: events by its last planning task,
// faults by its last cycle. `run`: the scenario read so far (max_sim_time_s and planner).
std::vector<io::TimedCommand> read_events(const std::optional<Value>& section, const Scenario& run);
std::vector<FaultInjection> read_faults(const std::optional<Value>& section, const Scenario& run,
                                        double cycle_time_s);

// path.cpp: `directory` is the scenario file's, for a relative `joints.csv`.
PathConfig read_path(const Value& section, const std::filesystem::path& directory);

// pieces.cpp: the `pieces` list of a task-space path (rough_period_s bounds the number of
// positions they make), and each piece's geometry and speed profile, as load_scenario checks them
// and joint_input samples them (both throw std::invalid_argument).
std::vector<TaskPiece> read_pieces(const Value& list, double rough_period_s);
robot::TaskPath piece_path(const TaskPiece& piece);
robot::SpeedProfile piece_profile(const TaskPiece& piece, double length_mm);

// A file named by the scenario: relative to `directory`, normalised, absolute. Fails at `value`
// naming the resolved path when it is not an existing regular file.
std::string resolve_file(const Value& value, const std::filesystem::path& directory);

}  // namespace mrtsltp::sim::scenario_detail
