#include "scenario_joint_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "scenario_yaml.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

// A file this large is not a path of at most max_rows rows; refusing it early keeps a stray
// binary from being read into memory line by line.
constexpr std::uintmax_t kMaxFileBytes = 256u << 20;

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
    const std::size_t lead = std::min(raw.size(), raw.find_first_not_of(" \t"));
    fields.push_back({trim(raw), static_cast<int>(begin + lead) + 1});
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

double parse_number(const std::string& path, int line, const Field& f, const std::string& name) {
  double value = 0;
  const char* first = f.text.data();
  const char* last = first + f.text.size();
  if (!f.text.empty() && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (f.text.empty() || error != std::errc() || end != last) {
    fail(path, line, f.column, name, quoted(std::string(f.text)) + " is not a number");
  }
  if (!std::isfinite(value)) fail(path, line, f.column, name, "value is not finite");
  return value;
}

bool skippable(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

// The role of each header column: the axis (0-based), or kTime.
constexpr int kTime = -1;

std::vector<int> read_header(const std::string& path, int line, const std::vector<Field>& fields, int axes) {
  std::vector<int> roles;
  for (const Field& f : fields) {
    const std::string name(f.text);
    int role = kTime;
    if (name == "vf") {
      fail(path, line, f.column, name, "a scenario's joint path takes times (a t column), not feeds");
    } else if (name.size() >= 2 && name.size() <= 4 && name[0] == 'q' && name[1] != '0' &&
               name.find_first_not_of("0123456789", 1) == std::string::npos) {
      role = std::stoi(name.substr(1)) - 1;
      if (role >= axes) {
        fail(path, line, f.column, name, "the robot has " + std::to_string(axes) + " axes (q1..q" + std::to_string(axes) + ")");
      }
    } else if (name != "t") {
      fail(path, line, f.column, name,
           "unknown column (expected q1..q" + std::to_string(axes) + ", and optionally t); is the header line missing?");
    }
    if (std::find(roles.begin(), roles.end(), role) != roles.end()) fail(path, line, f.column, name, "column appears twice");
    roles.push_back(role);
  }
  for (int j = 0; j < axes; ++j) {
    if (std::find(roles.begin(), roles.end(), j) == roles.end()) {
      fail(path, line, 1, "q" + std::to_string(j + 1), "column is missing (the robot has " + std::to_string(axes) + " axes)");
    }
  }
  return roles;
}

}  // namespace

JointCsv read_joint_csv(const std::string& path, int axes, std::size_t max_rows) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kMaxFileBytes) fail(path, 0, 0, "", "the file is larger than 256 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, 0, "", "cannot open the file");
  std::vector<int> roles;
  JointCsv table;
  std::string text;
  int line_number = 0;
  int header_line = 0;
  while (std::getline(in, text)) {
    ++line_number;
    if (skippable(text)) continue;
    const std::vector<Field> fields = split(text);
    if (roles.empty()) {
      header_line = line_number;
      roles = read_header(path, line_number, fields, axes);
      continue;
    }
    if (fields.size() != roles.size()) {
      fail(path, line_number, 0, "", "row has " + std::to_string(fields.size()) + " fields, the header has " +
                                         std::to_string(roles.size()));
    }
    if (table.positions.size() == max_rows) fail(path, line_number, 0, "", "more than " + std::to_string(max_rows) + " rows");
    Eigen::VectorXd q(axes);
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string name = roles[c] == kTime ? "t" : "q" + std::to_string(roles[c] + 1);
      const double value = parse_number(path, line_number, fields[c], name);
      if (roles[c] != kTime) {
        q[roles[c]] = value;
      } else {
        if (!table.times.empty() && !(value > table.times.back())) {
          fail(path, line_number, fields[c].column, "t", "times must increase strictly");
        }
        table.times.push_back(value);
      }
    }
    table.positions.push_back(std::move(q));
    table.lines.push_back(line_number);
  }
  if (roles.empty()) fail(path, 0, 0, "", "the file is empty: expected a header line q1,...,q" + std::to_string(axes));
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

}  // namespace mrtsltp::sim::scenario_detail
