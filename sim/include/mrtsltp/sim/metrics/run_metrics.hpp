// The figures of a run and its verdict against the scenario's thresholds: tracking errors (joint,
// and Cartesian by forward kinematics of preset and actual), the preset's velocity and
// acceleration against the limits, the duration and the faults.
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

struct RunMetrics {
  robot::Vector6d max_joint_error_rad = robot::Vector6d::Zero();  // per axis, |actual - command|
  double max_joint_error_overall_rad = 0;
  double max_cartesian_error_mm = 0;
  robot::Vector6d max_velocity_ratio =
      robot::Vector6d::Zero();  // of the preset, by finite differences
  robot::Vector6d max_acceleration_ratio = robot::Vector6d::Zero();
  std::vector<Eigen::Vector3d> command_tcp_mm, actual_tcp_mm;  // per cycle, forward kinematics
  std::vector<ThresholdResult> thresholds;
  bool passed = false;
};

RunMetrics evaluate(const Scenario& scenario, const RunRecord& record);

}  // namespace mrtsltp::sim
