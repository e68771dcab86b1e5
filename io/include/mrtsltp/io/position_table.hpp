// The text form of the planner's input (docs/cli.md, "Input: the position CSV"): a CSV with a
// header, then one row per position. Columns q1..qN (N from 1 to 32, any order) are the positions;
// an optional `t` column gives times (the feed of segment i is L_i / (t_{i+1} - t_i)), an optional
// `vf` column the feed of the segment that starts on that row. Blank lines and lines starting with
// '#' are skipped. The caller opens the file and passes the stream; this only parses.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <istream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrtsltp/planner/waypoints.hpp"

namespace mrtsltp::io {

// The longest line the reader accepts, in bytes (without its line end): 32 axes and a time in
// their longest exact decimal form with room to spare, far below what would cost memory.
constexpr std::size_t kMaxLineBytes = 1 << 16;

struct PositionTable {
  int axes = 0;
  // One position per data row; the `t` column as times, the `vf` column as feeds (empty when
  // absent).
  planner::Waypoints waypoints;
  std::vector<int> lines;  // each row's line in the text (1-based)
};

struct PositionTableRules {
  int axes = 0;               // 0: as many as the header names (1..32); else exactly this many
  bool feeds_allowed = true;  // accept a `vf` column
  std::size_t max_rows = std::numeric_limits<std::size_t>::max();
  // Called for each position value with its axis (0-based): an empty string accepts it, else the
  // reason it is refused, reported at the value's line and column (e.g. a joint's range).
  std::function<std::string(int axis, double value)> check_position;
};

// "NAME:LINE:COLUMN: FIELD: what is wrong" (LINE, COLUMN and FIELD left out where they do not
// apply), where NAME is what the caller called the text, usually its file's path.
class PositionTableError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws PositionTableError for a missing or malformed header, ragged rows, values that are not
// finite numbers, times that do not increase, feeds that are not > 0, too many rows, a line longer
// than kMaxLineBytes, a position check_position refuses, or fewer than 2 distinct positions. User
// text in messages is escaped and cut (io/message_text.hpp).
PositionTable read_position_table(std::istream& in, const std::string& name,
                                  const PositionTableRules& rules = {});

}  // namespace mrtsltp::io
