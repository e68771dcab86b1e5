#include "position_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "commands.hpp"

namespace mrtsltp::app {

namespace {

struct Field {
  std::string_view text;
  int column;  // 1-based character column of the field's first character
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::string_view raw = line.substr(begin, comma == std::string_view::npos ? line.npos : comma - begin);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    fields.push_back({trim(raw), static_cast<int>(begin + lead) + 1});
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

[[noreturn]] void fail(const std::string& path, int line, int column, const std::string& field,
                       const std::string& what) {
  std::ostringstream message;
  message << path;
  if (line > 0) message << ":" << line;
  if (line > 0 && column > 0) message << ":" << column;
  message << ": ";
  if (!field.empty()) message << "field '" << field << "': ";
  message << what;
  throw UsageError(message.str());
}

double parse_number(const std::string& path, int line, const Field& f, const std::string& name) {
  double value = 0;
  const char* first = f.text.data();
  const char* last = first + f.text.size();
  if (!f.text.empty() && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (f.text.empty() || error != std::errc() || end != last) {
    fail(path, line, f.column, name, "'" + std::string(f.text) + "' is not a number");
  }
  if (!std::isfinite(value)) fail(path, line, f.column, name, "value is not finite");
  return value;
}

bool skippable(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

}  // namespace

PositionTable read_position_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, 0, "", "cannot open the file");
  // Roles of the columns, by position: axis index (0-based), or -1 for t, -2 for vf.
  constexpr int kTime = -1, kFeed = -2;
  std::vector<int> roles;
  std::vector<std::string> names;
  PositionTable table;
  std::string text;
  int line_number = 0;
  int header_line = 0;
  while (std::getline(in, text)) {
    ++line_number;
    if (skippable(text)) continue;
    const std::vector<Field> fields = split(text);
    if (roles.empty()) {
      header_line = line_number;
      std::map<int, int> axis_columns;
      for (const Field& f : fields) {
        const std::string name(f.text);
        int role = 0;
        if (name == "t") {
          role = kTime;
        } else if (name == "vf") {
          role = kFeed;
        } else if (name.size() >= 2 && name[0] == 'q' && name.find_first_not_of("0123456789", 1) == std::string::npos &&
                   name[1] != '0' && name.size() <= 4) {
          role = std::stoi(name.substr(1)) - 1;
        } else {
          fail(path, line_number, f.column, name,
               "unknown column (expected q1..qN, and optionally t or vf); is the header line missing?");
        }
        for (std::size_t c = 0; c < roles.size(); ++c) {
          if (roles[c] == role) fail(path, line_number, f.column, name, "column appears twice");
        }
        if (role >= 0) axis_columns[role] = f.column;
        roles.push_back(role);
        names.push_back(name);
      }
      const int axes = static_cast<int>(axis_columns.size());
      if (axes == 0) fail(path, line_number, 1, "", "the header names no position column q1..qN");
      if (axes > 32) fail(path, line_number, 1, "", "at most 32 axes are supported, got " + std::to_string(axes));
      for (int j = 0; j < axes; ++j) {
        if (!axis_columns.count(j)) {
          fail(path, line_number, 1, "q" + std::to_string(j + 1),
               "column is missing (the header has " + std::to_string(axes) + " position columns)");
        }
      }
      const bool has_t = std::count(roles.begin(), roles.end(), kTime) > 0;
      const bool has_vf = std::count(roles.begin(), roles.end(), kFeed) > 0;
      if (has_t && has_vf) fail(path, line_number, 1, "", "give either a t or a vf column, not both");
      table.axes = axes;
      continue;
    }
    if (fields.size() != roles.size()) {
      fail(path, line_number, 0, "", "row has " + std::to_string(fields.size()) + " fields, the header has " +
                                         std::to_string(roles.size()));
    }
    Eigen::VectorXd q(table.axes);
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const double value = parse_number(path, line_number, fields[c], names[c]);
      if (roles[c] >= 0) {
        q[roles[c]] = value;
      } else if (roles[c] == kTime) {
        if (!table.times.empty() && !(value > table.times.back())) {
          fail(path, line_number, fields[c].column, "t", "times must increase strictly");
        }
        table.times.push_back(value);
      } else {
        table.feeds.push_back(value);
        // The last row's vf starts no segment; its value is read but not used.
      }
    }
    table.positions.push_back(std::move(q));
    table.lines.push_back(line_number);
  }
  if (roles.empty()) fail(path, line_number, 0, "", "the file is empty: expected a header line q1,...,qN");
  for (std::size_t i = 0; i + 1 < table.feeds.size(); ++i) {
    if (!(table.feeds[i] > 0)) {
      fail(path, table.lines[i], 0, "vf", "feed velocity must be > 0, got " + std::to_string(table.feeds[i]));
    }
  }
  bool distinct = false;
  for (std::size_t i = 1; i < table.positions.size() && !distinct; ++i) {
    distinct = table.positions[i] != table.positions[0];
  }
  if (!distinct) {
    fail(path, header_line, 0, "", "needs at least 2 distinct positions, found " +
                                       std::string(table.positions.empty() ? "no data rows" : "only one"));
  }
  return table;
}

double feed_of_segment_ending_at(const PositionTable& table, std::size_t row) {
  if (!table.times.empty()) {
    const double length = (table.positions[row] - table.positions[row - 1]).norm();
    if (length == 0) return std::numeric_limits<double>::infinity();  // repeated point, merged
    return length / (table.times[row] - table.times[row - 1]);
  }
  if (!table.feeds.empty()) return table.feeds[row - 1];
  return std::numeric_limits<double>::infinity();
}

}  // namespace mrtsltp::app
