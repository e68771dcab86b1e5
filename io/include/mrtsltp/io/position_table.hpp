// The text form of the planner's input (docs/cli.md, "Input: the position CSV"): a CSV with a
// header, then one row per position. Columns q1..qN (N from 1 to 32, any order) are the positions;
// an optional `t` column gives times (the feed of segment i is L_i / (t_{i+1} - t_i)), an optional
// `vf` column the feed of the segment that starts on that row. Blank lines and lines starting with
// '#' are skipped. The caller opens the file and passes the stream; this only parses: as a whole
// (read_position_table), or row by row as the planner consumes them (PositionReader).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <istream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrtsltp/planner/position_source.hpp"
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

// One data row of the text.
struct PositionRow {
  Eigen::VectorXd position;
  double time = 0;  // the `t` column, when there is one
  double feed = 0;  // the `vf` column, when there is one (checked > 0 once a segment starts on it)
  int line = 0;     // 1-based
};

// The text read row by row, holding one line at a time whatever its length: what `plan` streams.
// The checks and messages are read_position_table's, each as soon as the text shows it: the end's
// (no data, fewer than 2 distinct positions) when next() reaches the end.
class PositionReader {
 public:
  // Reads through the header. Throws PositionTableError. Keeps references to `in`.
  PositionReader(std::istream& in, std::string name, PositionTableRules rules = {});
  ~PositionReader();
  PositionReader(const PositionReader&) = delete;
  PositionReader& operator=(const PositionReader&) = delete;

  int axes() const;
  bool has_times() const;
  bool has_feeds() const;
  // The next data row into `row` (its position already of axes() size is reused); false at the
  // end of the text, after the end's checks. Throws PositionTableError.
  bool next(PositionRow& row);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The rows of a PositionReader as the planner's source of positions (buffer 1 read as it goes),
// each segment's feed V_F from the `t` or `vf` column as planner::feed_of_segment_ending_at gives
// it for a whole table. Reads one row ahead, to know when the path ends.
class PositionStream final : public planner::PositionSource {
 public:
  // Reads the first row, the planner's start. Throws PositionTableError (no data rows).
  explicit PositionStream(PositionReader& reader);
  const Eigen::VectorXd& start() const { return current_.position; }
  bool exhausted() override;
  const Eigen::VectorXd* next(double& feed) override;
  // The line of the position handed out last (the start's before any), and the rows read so far.
  int line() const { return current_.line; }
  std::int64_t rows() const { return rows_; }

 private:
  PositionReader& reader_;
  PositionRow previous_, current_, ahead_;
  bool has_ahead_ = false, at_end_ = false;
  std::int64_t rows_ = 0;
};

}  // namespace mrtsltp::io
