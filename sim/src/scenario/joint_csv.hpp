// The joint positions of a scenario's `path.joints.csv`: the CSV that `mrtsltp plan` reads
// (docs/cli.md, io/position_table.hpp), with the robot's six axes and an optional `t`
// column; the `vf` column is not accepted, since a scenario's path carries times only
// (PathConfig::joints).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "mrtsltp/io/position_table.hpp"

namespace mrtsltp::sim::scenario_detail {

// Throws ScenarioError "PATH:LINE:COLUMN: COLUMN: what is wrong" for an unreadable file, a missing
// or malformed header (columns q1..q<axes> and optionally t, in any order), ragged rows, values
// that are not finite numbers, times that do not increase, more than max_rows rows, a value that
// `check_position` refuses (io::PositionTableRules), or fewer than 2 distinct positions. Blank
// lines and lines starting with '#' are skipped.
io::PositionTable read_joint_csv(
    const std::string& path, int axes, std::size_t max_rows,
    const std::function<std::string(int axis, double value)>& check_position);

}  // namespace mrtsltp::sim::scenario_detail
