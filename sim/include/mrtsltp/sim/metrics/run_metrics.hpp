// The figures of a run and its verdict against the scenario's thresholds (each figure is defined
// once, in docs/run-output.md): tracking errors in the drive's frame (the demand of the instant
// against the encoder, joint and Cartesian by forward kinematics) and in the controller's (the
// preset of the same cycle against the encoder), the load side's Cartesian error, the contour
// errors of the preset and of the tool against the intended path, the torques against their
// limits, the preset's velocity and acceleration against the limits, how the tool settles, the
// duration and the faults.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

struct ThresholdResult {
  std::string name;  // the threshold's key, e.g. "max_joint_error_rad"
  double limit = 0;  // NaN for the non-numeric checks (fault, end)
  double value = 0;  // NaN when not applicable
  bool passed = false;
  std::string detail;  // one line for a person: what was expected and what happened
};

// NaN marks a figure that the run cannot give (no intended path, no rest at the end; every figure
// of a run that ended before its first cycle).
struct RunMetrics {
  // Drive frame: |actual - command| per axis (the following error, 0x60F4), and the tool distance.
  robot::Vector6d max_joint_error_rad = robot::Vector6d::Zero();
  double max_joint_error_overall_rad = 0;
  double max_cartesian_error_mm = 0;
  // Controller frame: |actual - preset| of the same cycle, over the planned cycles.
  robot::Vector6d max_controller_frame_joint_error_rad = robot::Vector6d::Zero();
  double max_controller_frame_joint_error_overall_rad = 0;
  double max_controller_frame_cartesian_error_mm = 0;
  // The load side's tool against the command's, drive frame.
  double max_load_side_cartesian_error_mm = 0;
  // Distance from the intended path: of the preset's tool (planned cycles) and of the load side's
  // tool (every cycle).
  double max_preset_contour_error_mm = 0;
  double max_contour_error_mm = 0;
  robot::Vector6d max_torque_ratio = robot::Vector6d::Zero();  // |total motor torque| / limit
  // Of the preset over the planned cycles, by finite differences.
  robot::Vector6d max_velocity_ratio = robot::Vector6d::Zero();
  robot::Vector6d max_acceleration_ratio = robot::Vector6d::Zero();
  double residual_vibration_mm = 0;
  double settling_time_s = 0;
  // t(rest row): when the drives' demand came to rest for good, the motion's own end; duration_s
  // adds the servo's settling to standstill (docs/run-output.md).
  double demand_rest_s = 0;
  // Per cycle, forward kinematics, mm.
  std::vector<Eigen::Vector3d> command_tcp_mm, actual_tcp_mm, preset_tcp_mm, load_tcp_mm;
  // Per cycle, distance from the intended path of the load side's tool and of the preset's
  // (planned cycles only), mm; NaN where not measured.
  std::vector<double> contour_mm, preset_contour_mm;
  std::vector<ThresholdResult> thresholds;
  bool passed = false;
};

RunMetrics evaluate(const Scenario& scenario, const RunRecord& record);

}  // namespace mrtsltp::sim
