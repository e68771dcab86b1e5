// A scenario: one case of the harness (robot, limits, planner settings, path, timed events, drive
// and bus settings, injected faults, pass/fail thresholds, rendering), read from a YAML file.
// The file format is documented in docs/scenarios.md; this is its in-memory form, already
// validated: every field is in range and consistent, paths are resolved relative to the file.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mrtsltp/io/command_schedule.hpp"
#include "mrtsltp/planner/limits.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/planner/waypoints.hpp"
#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/sim/ethercat/parameters.hpp"
#include "mrtsltp/sim/scenario/plant.hpp"

namespace mrtsltp::sim {

// "FILE:LINE:COLUMN: field.path: what is wrong" (LINE and COLUMN 1-based; omitted when unknown).
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One task-space piece of a path: a line, or the arc through start, middle and end.
struct TaskPiece {
  enum class Kind { Line, Arc };
  enum class Profile { Constant, Trapezoidal, SType };
  Kind kind = Kind::Line;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), middle = Eigen::Vector3d::Zero(),
                  end = Eigen::Vector3d::Zero();  // mm, base frame
  // Tool orientation at start, middle (arcs) and end; all equal when the file gives one
  // `orientation` for the piece.
  Eigen::Matrix3d start_orientation = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d middle_orientation = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d end_orientation = Eigen::Matrix3d::Identity();
  double speed_mm_s = 0;  // cruise speed along the path, > 0
  Profile profile = Profile::Constant;
  double accel_mm_s2 = 0;  // Trapezoidal and SType, > 0
  double jerk_mm_s3 = 0;   // SType, > 0
  int line = 0;            // where the piece starts in the file, for reachability errors
};

struct PathConfig {
  enum class Source { Joints, TaskSpace, PaperCase };
  Source source = Source::Joints;
  // Joints: positions (rad) inline or from a CSV (t,q1..q6 or q1..q6, as `mrtsltp plan` reads),
  // with optional times (s) giving the feeds as L / dt; no times: unlimited feed. Never feeds.
  planner::Waypoints joints;
  std::string joint_csv;  // absolute path when the positions came from a file
  // TaskSpace: pieces in order (each starts where the previous ended), rough-interpolated every
  // rough_period_s and converted by inverse kinematics, starting on the branch nearest ik_seed.
  std::vector<TaskPiece> pieces;
  double rough_period_s = 0.002;
  robot::Vector6d ik_seed = robot::Vector6d::Zero();
  // PaperCase: one of paper_case_names() (robot/path.hpp).
  std::string paper_case;
};

// The controller's settings: the planner's own options (the file's lookahead,
// interpolation_period_s, the communication task's period T, and corner_tolerance_rad), and what
// the controller adds around it (section 5, Fig. 28).
struct PlannerConfig {
  planner::PlannerOptions options;
  double planning_period_s = 0.020;  // the planning task's period (paper: 20 ms)
  int buffer_samples = 50;           // buffer 3 is refilled to this many samples
  int filter_taps = 0;               // S-filter taps per stage, 0 = off
};

// What a run's fault was: a drive's (by its error code) or the controller's own.
enum class FaultKind {
  FollowingError,   // a drive's following error (0x8611)
  Watchdog,         // a drive missed too many frames (0x8130)
  Communication,    // a drive lost fieldbus control: its ESM left Op (0x7500)
  DriveFault,       // any other drive error code
  Underrun,         // the controller's buffer 3 ran empty while there was path left to give
  PhysicsDiverged,  // MuJoCo warned that the state blew up: the run ends at once (no stop)
};
// "following_error", "watchdog", "communication", "drive_fault", "underrun", "physics_diverged":
// the one spelling in
// scenario files (thresholds.expected_fault), summary.json and the report.
const char* fault_kind_name(FaultKind kind);

// A fault injected into the simulation at a given time.
struct FaultInjection {
  enum class Kind {
    BlockJoint,  // the joint is held mechanically (a collision): its drive must trip on following
                 // error
    LoseFrames,  // the bus loses every frame from time_s for duration_s: the drives' watchdog trips
    StallPlanner,  // the planning task does not run from time_s for duration_s: buffer 3 underruns
  };
  Kind kind = Kind::BlockJoint;
  double time_s = 0;
  int axis = 0;           // 0-based, BlockJoint
  double duration_s = 0;  // LoseFrames, StallPlanner
};

// Pass/fail limits on the run's figures (docs/run-output.md defines each); an absent one is not
// checked.
struct Thresholds {
  std::optional<double> max_joint_error_rad;     // drive frame: |command - actual|, any axis
  std::optional<double> max_cartesian_error_mm;  // drive frame: the tool-centre distance
  std::optional<double> max_controller_frame_joint_error_rad;     // |preset - actual|, any axis
  std::optional<double> max_controller_frame_cartesian_error_mm;  // their tool-centre distance
  std::optional<double> max_load_side_cartesian_error_mm;  // load side's tool against command's
  std::optional<double> max_preset_contour_error_mm;       // preset's tool from the intended path
  std::optional<double> max_contour_error_mm;              // load side's tool from it
  std::optional<double> max_torque_ratio;  // max over axes of |total motor torque| / limit
  std::optional<double> max_vel_ratio;     // max over axes of max |v| / V_max of the preset
  std::optional<double> max_acc_ratio;     // likewise for acceleration
  std::optional<double> max_residual_vibration_mm;  // tool's peak to peak until settled
  std::optional<double> max_settling_time_s;        // from the demand's rest to settled
  std::optional<double> max_duration_s;             // time to reach the end (or the expected stop)
  bool must_end_at_rest = true;                     // every joint at rest when the run ends
  // None (no fault may occur), or the fault the run must end with: FollowingError, Watchdog or
  // Underrun. When a fault is expected, the run passes only if it occurs and ends in a
  // controlled stop.
  std::optional<FaultKind> expected_fault;
};

struct RenderConfig {
  bool enabled = true;
  std::vector<double> frame_times_s;  // empty: 6 frames evenly over the run
  int width = 1280, height = 720;
};

struct Scenario {
  std::string name;  // defaults to the file's stem
  std::string description;
  std::string file;        // absolute path of the YAML file
  std::string model_file;  // absolute path of the MJCF
  // Where the model was named, for errors about it: "FILE:LINE:COLUMN: model" (just "FILE: model"
  // when the default was taken).
  std::string model_origin;
  planner::AxisLimits limits;  // 6 axes
  PlannerConfig planner;
  PathConfig path;
  std::vector<io::TimedCommand> events;  // velocity tuning, stop, resume at given times
  PlantParameters plant = plant_preset(PlantPreset::Loaded);  // the mechanics
  ethercat::DriveParameters drive;  // gear ratio and torque limit: per axis from `plant`
  ethercat::BusParameters bus;
  std::vector<FaultInjection> faults;
  Thresholds thresholds;
  RenderConfig render;
  double max_sim_time_s = 60;  // the run is cut (and fails) if it has not ended by then
  // A variant of a sweep: the swept keys (dotted) and this variant's values as YAML text, and the
  // sweep's name (the file's `name`, which `name` extends by the values).
  std::vector<std::pair<std::string, std::string>> sweep;
  std::string sweep_name;
};

// The run's cycles are t = k T (T = planner.options.period) for k < run_cycles(scenario): every k
// with t + T/2 <= max_sim_time_s, half a period being the slack within which an event or fault is
// due (io::CommandSchedule::deliver, FaultInjector::inject_due). Rounding, not floor: 0.3 / 0.001
// is 299.99999999999994, and floor would cut a 0.3 s run one cycle short.
std::size_t run_cycles(const Scenario& scenario);
// The planning task runs on the cycles k that are multiples of this (section 5.1).
std::size_t planning_cycles(const Scenario& scenario);
// The run's last cycle that is a multiple of `every` (1: its last cycle; planning_cycles: its last
// planning task); none when the run has no cycle.
std::optional<std::size_t> last_cycle(const Scenario& scenario, std::size_t every);

// Reads and validates a scenario file. Throws ScenarioError for unknown keys, wrong types, values
// out of range or inconsistent, missing files, malformed YAML (with its line and column).
Scenario load_scenario(const std::string& path);

// A file with `sweep:` (docs/scenarios.md) is a grid of variants: how many (1 without a sweep; a
// bad sweep throws ScenarioError), and variant `index` (0-based, the last key varying fastest),
// named NAME-KEY_VALUE..., its values in Scenario::sweep, validated like any scenario with errors
// at the list element. load_scenario(path) is variant 0.
std::size_t scenario_variant_count(const std::string& path);
Scenario load_scenario(const std::string& path, std::size_t index);

// The planner's input of a scenario: the joint positions and their times (feeds; none: unlimited
// feed), from the path section (task-space pieces and paper cases through inverse kinematics).
// Throws ScenarioError naming the file, line and piece for unreachable poses or branch jumps.
planner::Waypoints joint_input(const Scenario& scenario);

}  // namespace mrtsltp::sim
