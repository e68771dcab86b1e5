// Reads the input of `mrtsltp plan`: a CSV of joint positions with optional times or feeds
// (shared/DESIGN.md, "mrtsltp plan"). Errors name the file, line, column and field.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mrtsltp::app {

struct PositionTable {
  int axes = 0;
  std::vector<Eigen::VectorXd> positions;  // one per data row
  std::vector<int> lines;                  // file line of each data row (1-based)
  std::vector<double> times;               // `t` column, empty when absent
  std::vector<double> feeds;               // `vf` column, empty when absent
};

// Throws UsageError "PATH:LINE:COLUMN: field 'NAME': what is wrong" for an unreadable file, a
// missing or malformed header, ragged rows, values that are not finite numbers, times that do not
// increase, feeds that are not > 0, or fewer than 2 distinct positions.
PositionTable read_position_csv(const std::string& path);

// The feed velocity of the segment that ends at row i (i >= 1): from `t` the paper's "distance
// divided by the sampling period", from `vf` the value on the row where the segment starts,
// otherwise unlimited.
double feed_of_segment_ending_at(const PositionTable& table, std::size_t row);

}  // namespace mrtsltp::app
