// The files of one run (docs/run-output.md) in memory, as the report needs them, and their readers.
// The readers check what the plots rely on and throw RunReportError naming the file, line, column
// and field of the first problem.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mrtsltp/report/page/html_report.hpp"

namespace mrtsltp::report::detail {

inline constexpr int kAxes = 6;

using AxisSignals = std::array<std::vector<double>, kAxes>;  // [axis][sample]
using XyzSignals = std::array<std::vector<double>, 3>;       // [x, y, z][sample]

// trajectory.csv: one row per control cycle, times strictly increasing, at least two rows.
struct RunTrajectory {
  std::vector<double> t;  // s
  AxisSignals cmd_q;      // preset, rad
  AxisSignals act_q;      // actual, rad
  XyzSignals cmd_xyz;     // tool centre of the preset, mm
  XyzSignals act_xyz;     // tool centre of the actual, mm
  // The other frames' columns, empty when the file has none (written before them): the
  // controller's preset, the motor torques, their tool centres, and the distances from the
  // intended path (NaN where not measured).
  AxisSignals preset_q;             // rad
  AxisSignals torque;               // Nm
  XyzSignals preset_xyz, load_xyz;  // mm
  std::vector<double> preset_contour_mm, contour_mm;
};

// input.csv: the planner's input positions. `t` is empty when the feed was unlimited (the column
// is there with empty cells); otherwise strictly increasing.
struct RunInput {
  std::vector<double> t;  // s
  AxisSignals q;          // rad
};

struct RunEvent {
  std::string kind;  // "override", "stop", "resume" (others are shown as given)
  double time_s = 0.0;
  std::optional<double> factor;                                 // override only
  std::optional<double> effect_s, first_change_s, new_speed_s;  // absent or null: never happened
};

struct RunFault {
  double time_s = 0.0;
  int joint = 0;  // 1-based ("axis" in summary.json); 0: the controller's own (an underrun)
  std::string code;
  std::string what;
};

// summary.json. Required: scenario, model, passed, duration_s, thresholds; everything else is
// shown when present and checked for its type then.
struct RunSummary {
  std::string scenario;
  std::string scenario_file;
  std::string description;
  std::string model;  // absolute, or resolved against the run directory by the reader
  bool passed = false;
  std::optional<double> duration_s;     // null: not measured (the run recorded no cycle)
  std::optional<double> demand_rest_s;  // the motion's own end; null: the run did not end at rest
  std::string end;
  std::optional<double> max_joint_error_rad;
  std::vector<double> max_joint_error_per_axis;  // rad
  std::optional<double> max_cartesian_error_mm;
  std::optional<double> max_controller_frame_joint_error_rad;
  std::vector<double> max_controller_frame_joint_error_per_axis;  // rad
  std::optional<double> max_controller_frame_cartesian_error_mm;
  std::optional<double> max_load_side_cartesian_error_mm;
  std::optional<double> max_preset_contour_error_mm, max_contour_error_mm;  // null: no path
  std::vector<double> max_torque_ratio;                                     // per axis
  std::vector<double> max_vel_ratio, max_acc_ratio;                         // per axis
  std::optional<double> residual_vibration_mm, settling_time_s;  // null: no rest at the end
  std::optional<double> planned_cycles;                // rows whose preset came from the planner
  std::vector<double> max_velocity, max_acceleration;  // limits per axis; empty: not given
  std::vector<double> max_torque_nm;                   // the drives' torque limits; likewise
  std::vector<ThresholdRow> thresholds;
  std::vector<RunEvent> events;
  std::vector<RunFault> faults;
  std::optional<double> realtime_factor;
  std::optional<double> planner_replans, plan_us_median, plan_us_max;
  std::optional<double> bus_round_trip_cycles, bus_lost_frames;
  std::vector<double> frame_times_s;  // empty: the report chooses
};

RunTrajectory read_trajectory_csv(const std::string& path);
RunInput read_input_csv(const std::string& path);
RunSummary read_run_summary(const std::string& path);

}  // namespace mrtsltp::report::detail
