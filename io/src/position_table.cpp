#include "mrtsltp/io/position_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

#include "mrtsltp/planner/limits.hpp"
#include "mrtsltp/planner/realtime.hpp"

namespace mrtsltp::io {

namespace {

constexpr int kTime = -1, kFeed = -2;  // column roles besides the axes (0-based)

struct Field {
  std::string_view text;
  int column;  // 1-based character column of the field's first character
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::string_view raw =
        line.substr(begin, comma == std::string_view::npos ? line.npos : comma - begin);
    const std::size_t lead = std::min(raw.size(), raw.find_first_not_of(" \t"));
    fields.push_back({trim(raw), static_cast<int>(begin + lead) + 1});
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

// A field's text for a message: quoted, non-printable bytes escaped, long text cut.
std::string quoted(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (char c : text.substr(0, kMax)) {
    if (c >= 0x20 && c < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
      out += hex;
    }
  }
  return out + (text.size() > kMax ? "...'" : "'");
}

class Reader {
 public:
  Reader(const std::string& name, const PositionTableRules& rules) : name_(name), rules_(rules) {}

  [[noreturn]] void fail(int line, int column, const std::string& field,
                         const std::string& what) const {
    std::ostringstream m;
    m << name_;
    if (line > 0) m << ":" << line;
    if (line > 0 && column > 0) m << ":" << column;
    m << ": ";
    if (!field.empty()) m << field << ": ";
    m << what;
    throw PositionTableError(m.str());
  }

  void header(int line, const std::vector<Field>& fields) {
    int highest = 0;
    for (const Field& f : fields) {
      const std::string name(f.text);
      int role = 0;
      if (name == "t") {
        role = kTime;
      } else if (name == "vf") {
        if (!rules_.feeds_allowed)
          fail(line, f.column, name, "feeds are not accepted here, only times (a t column)");
        role = kFeed;
      } else if (name.size() >= 2 && name.size() <= 4 && name[0] == 'q' && name[1] != '0' &&
                 name.find_first_not_of("0123456789", 1) == std::string::npos) {
        role = std::stoi(name.substr(1)) - 1;
        if (rules_.axes > 0 && role >= rules_.axes) {
          fail(line, f.column, name,
               "the robot has " + std::to_string(rules_.axes) + " axes (q1..q" +
                   std::to_string(rules_.axes) + ")");
        }
        if (role >= planner::kMaxAxes)
          fail(line, f.column, name,
               "at most " + std::to_string(planner::kMaxAxes) + " axes are supported");
        highest = std::max(highest, role + 1);
      } else {
        fail(line, f.column, name,
             "unknown column (expected q1..qN, and optionally t" +
                 std::string(rules_.feeds_allowed ? " or vf" : "") +
                 "); is the header line missing?");
      }
      if (std::find(roles_.begin(), roles_.end(), role) != roles_.end())
        fail(line, f.column, name, "column appears twice");
      roles_.push_back(role);
      names_.push_back(name);
    }
    table_.axes = rules_.axes > 0 ? rules_.axes : highest;
    if (table_.axes == 0) fail(line, 1, "", "the header names no position column q1..qN");
    for (int j = 0; j < table_.axes; ++j) {
      if (std::find(roles_.begin(), roles_.end(), j) == roles_.end()) {
        fail(line, 1, "q" + std::to_string(j + 1),
             "column is missing (the header has q1..q" + std::to_string(table_.axes) + ")");
      }
    }
    const bool times = std::find(roles_.begin(), roles_.end(), kTime) != roles_.end();
    const bool feeds = std::find(roles_.begin(), roles_.end(), kFeed) != roles_.end();
    if (times && feeds) fail(line, 1, "", "give either a t or a vf column, not both");
  }

  void row(int line, const std::vector<Field>& fields) {
    if (fields.size() != roles_.size()) {
      fail(line, 0, "",
           "row has " + std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(roles_.size()));
    }
    if (table_.waypoints.positions.size() == rules_.max_rows)
      fail(line, 0, "", "more than " + std::to_string(rules_.max_rows) + " rows");
    Eigen::VectorXd q(table_.axes);
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const double value = number(line, fields[c], names_[c]);
      if (roles_[c] >= 0) {
        q[roles_[c]] = value;
      } else if (roles_[c] == kTime) {
        if (!table_.waypoints.times.empty() && !(value > table_.waypoints.times.back()))
          fail(line, fields[c].column, "t", "times must increase strictly");
        table_.waypoints.times.push_back(value);
      } else {
        table_.waypoints.feeds.push_back(
            value);  // the last row's vf starts no segment: read, not used
      }
    }
    table_.waypoints.positions.push_back(std::move(q));
    table_.lines.push_back(line);
  }

  PositionTable finish(int last_line) {
    if (roles_.empty())
      fail(last_line, 0, "", "the file is empty: expected a header line q1,...,qN");
    for (std::size_t i = 0; i + 1 < table_.waypoints.feeds.size(); ++i) {
      if (!(table_.waypoints.feeds[i] > 0))
        fail(table_.lines[i], 0, "vf",
             "feed velocity must be > 0, got " + std::to_string(table_.waypoints.feeds[i]));
    }
    bool distinct = false;
    for (std::size_t i = 1; i < table_.waypoints.positions.size() && !distinct; ++i) {
      distinct =
          !planner::is_repeated_point(table_.waypoints.positions[i], table_.waypoints.positions[0]);
    }
    if (!distinct) {
      fail(0, 0, "",
           "needs at least 2 distinct positions, found " +
               std::string(table_.waypoints.positions.empty() ? "no data rows" : "only one"));
    }
    return std::move(table_);
  }

  bool has_header() const { return !roles_.empty(); }

 private:
  double number(int line, const Field& f, const std::string& field) const {
    double value = 0;
    const char* first = f.text.data();
    const char* last = first + f.text.size();
    if (!f.text.empty() && *first == '+') ++first;
    const auto [end, error] = std::from_chars(first, last, value);
    if (f.text.empty() || error != std::errc() || end != last)
      fail(line, f.column, field, quoted(f.text) + " is not a number");
    if (!std::isfinite(value)) fail(line, f.column, field, "value is not finite");
    return value;
  }

  const std::string& name_;
  const PositionTableRules& rules_;
  std::vector<int> roles_;
  std::vector<std::string> names_;
  PositionTable table_;
};

}  // namespace

PositionTable read_position_table(std::istream& in, const std::string& name,
                                  const PositionTableRules& rules) {
  Reader reader(name, rules);
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (line == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0)
      text.erase(0, 3);  // a UTF-8 byte order mark
    const std::string_view trimmed = trim(text);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    const std::vector<Field> fields = split(text);
    if (reader.has_header()) {
      reader.row(line, fields);
    } else {
      reader.header(line, fields);
    }
  }
  return reader.finish(line);
}

}  // namespace mrtsltp::io
