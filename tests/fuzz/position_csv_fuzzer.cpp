// libFuzzer target: the position CSV reader (io/position_table.hpp) on arbitrary bytes.
//
// The text is read twice, as a whole (read_position_table) and row by row as `plan` streams it
// (PositionReader through PositionStream), and either way it must give the same table or the same
// error. What the reader promises is checked, and a broken promise aborts (a crash for libFuzzer):
// - the only exception is PositionTableError, whose message is one line, "NAME:" first (then
//   LINE:COLUMN: FIELD: where they apply), with the user's text escaped: no control character or
//   invalid UTF-8 reaches the terminal (docs/cli.md, "Exit status and errors");
// - an accepted table has 1 to 32 axes, at least 2 distinct positions, every value finite, times
//   strictly increasing, feeds > 0 where a segment starts, rows on increasing lines.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "mrtsltp/io/message_text.hpp"
#include "mrtsltp/io/position_table.hpp"
#include "mrtsltp/planner/limits.hpp"
#include "mrtsltp/planner/realtime.hpp"

namespace {

using mrtsltp::io::PositionTable;
using mrtsltp::io::PositionTableError;

const std::string kName = "fuzz.csv";

[[noreturn]] void violated(const std::string& what) {
  std::fprintf(stderr, "position_csv_fuzzer: invariant violated: %s\n", what.c_str());
  std::abort();
}

void check_message(const std::string& message) {
  if (message.rfind(kName + ":", 0) != 0)
    violated("message does not start with the name: " + message);
  if (mrtsltp::io::escaped(message) != message)
    violated("message has unescaped user text: " + mrtsltp::io::escaped(message));
}

// The whole table, or the error's message (prefixed "error: ").
struct Outcome {
  bool ok = false;
  std::string message;
  PositionTable table;
};

Outcome read_whole(const std::string& text) {
  Outcome outcome;
  std::istringstream in(text);
  try {
    outcome.table = mrtsltp::io::read_position_table(in, kName);
    outcome.ok = true;
  } catch (const PositionTableError& e) {
    outcome.message = e.what();
  }
  return outcome;
}

// As `plan` reads: the header, then the rows through the planner's source, one ahead.
Outcome read_streaming(const std::string& text) {
  Outcome outcome;
  std::istringstream in(text);
  try {
    mrtsltp::io::PositionReader reader(in, kName);
    mrtsltp::io::PositionStream stream(reader);
    outcome.table.axes = reader.axes();
    outcome.table.waypoints.positions.push_back(stream.start());
    double feed = 0;
    while (const Eigen::VectorXd* q = stream.next(feed)) {
      if (!(feed > 0)) violated("the stream hands out a feed that is not > 0");
      outcome.table.waypoints.positions.push_back(*q);
    }
    outcome.ok = true;
  } catch (const PositionTableError& e) {
    outcome.message = e.what();
  }
  return outcome;
}

void check_table(const PositionTable& table) {
  const auto& w = table.waypoints;
  if (table.axes < 1 || table.axes > mrtsltp::planner::kMaxAxes) violated("axes out of range");
  if (w.positions.size() < 2) violated("fewer than 2 positions accepted");
  if (w.positions.size() != table.lines.size()) violated("a line per row");
  if (!w.times.empty() && w.times.size() != w.positions.size()) violated("a time per row");
  if (!w.feeds.empty() && w.feeds.size() != w.positions.size()) violated("a feed per row");
  bool distinct = false;
  for (std::size_t i = 0; i < w.positions.size(); ++i) {
    if (w.positions[i].size() != table.axes) violated("a position of the wrong size");
    if (!w.positions[i].allFinite()) violated("a position that is not finite");
    if (i > 0 && !(table.lines[i] > table.lines[i - 1])) violated("lines do not increase");
    if (i > 0 && !w.times.empty() && !(w.times[i] > w.times[i - 1]))
      violated("times do not increase");
    if (!w.times.empty() && !std::isfinite(w.times[i])) violated("a time that is not finite");
    if (i + 1 < w.positions.size() && !w.feeds.empty() &&
        !(w.feeds[i] > 0 && std::isfinite(w.feeds[i])))
      violated("a feed that is not > 0 and finite");
    distinct = distinct || !mrtsltp::planner::is_repeated_point(w.positions[i], w.positions[0]);
  }
  if (!distinct) violated("fewer than 2 distinct positions accepted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Outcome whole = read_whole(text);
  const Outcome streamed = read_streaming(text);
  if (whole.ok != streamed.ok)
    violated("whole and streaming reads disagree: " + whole.message + " | " + streamed.message);
  if (!whole.ok) {
    check_message(whole.message);
    if (whole.message != streamed.message)
      violated("different messages: " + whole.message + " | " + streamed.message);
    return 0;
  }
  check_table(whole.table);
  if (whole.table.axes != streamed.table.axes ||
      whole.table.waypoints.positions != streamed.table.waypoints.positions)
    violated("whole and streaming reads give different positions");
  return 0;
}
