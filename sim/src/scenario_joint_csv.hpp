// The joint positions of a scenario's `path.joints.csv`: the CSV that `mrtsltp plan` reads
// (shared/DESIGN.md, io/position_table.hpp), with the robot's six axes and an optional `t`
// column; the `vf` column is not accepted, since a scenario's path carries times only
// (PathConfig::joint_times).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mrtsltp::sim::scenario_detail {

struct JointCsv {
  std::vector<Eigen::VectorXd> positions;  // one per data row, `axes` values each
  std::vector<double> times;               // `t` column, empty when absent
  std::vector<int> lines;                  // file line of each data row (1-based)
};

// Throws ScenarioError "PATH:LINE:COLUMN: COLUMN: what is wrong" for an unreadable file, a missing or
// malformed header (columns q1..q<axes> and optionally t, in any order), ragged rows, values that
// are not finite numbers, times that do not increase, more than max_rows rows, or fewer than 2
// distinct positions. Blank lines and lines starting with '#' are skipped.
JointCsv read_joint_csv(const std::string& path, int axes, std::size_t max_rows);

}  // namespace mrtsltp::sim::scenario_detail
