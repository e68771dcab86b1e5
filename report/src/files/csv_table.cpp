#include "csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "mrtsltp/report/page/run_report.hpp"

namespace mrtsltp::report::detail {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

struct Cell {
  std::string_view text;
  int column;  // 1-based character column where the cell starts
};

std::vector<Cell> split(std::string_view line) {
  std::vector<Cell> cells;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    cells.push_back({trim(line.substr(begin, end - begin)), static_cast<int>(begin) + 1});
    if (comma == std::string_view::npos) {
      return cells;
    }
    begin = comma + 1;
  }
}

}  // namespace

void fail_at(const std::string& path, int line, int column, const std::string& field,
             const std::string& what) {
  std::ostringstream message;
  message << path;
  if (line > 0) {
    message << ":" << line;
    if (column > 0) {
      message << ":" << column;
    }
  }
  message << ": ";
  if (!field.empty()) {
    message << "field '" << field << "': ";
  }
  message << what;
  throw RunReportError(message.str());
}

CsvTable::CsvTable(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail_at(path, 0, 0, "", "cannot open the file (is this a run directory?)");
  }
  std::string text;
  int line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    const std::string_view line = trim(text);
    if (line.empty()) {
      continue;
    }
    const std::vector<Cell> cells = split(text);
    if (names_.empty()) {
      for (const Cell& c : cells) {
        if (c.text.empty()) {
          fail_at(path, line_no, c.column, "", "empty column name in the header");
        }
        if (find(std::string(c.text)) >= 0) {
          fail_at(path, line_no, c.column, std::string(c.text), "column appears twice");
        }
        names_.emplace_back(c.text);
      }
      header_line_ = line_no;
      continue;
    }
    if (cells.size() != names_.size()) {
      fail_at(
          path, line_no, 0, "",
          std::to_string(cells.size()) + " cells, the header has " + std::to_string(names_.size()));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cells[i].text.empty()) {
        const char* first = cells[i].text.data();
        const char* last = first + cells[i].text.size();
        const auto [end, error] = std::from_chars(first, last, v);
        if (error != std::errc() || end != last) {
          fail_at(path, line_no, cells[i].column, names_[i],
                  "'" + std::string(cells[i].text) + "' is not a number");
        }
        if (!std::isfinite(v)) {
          fail_at(path, line_no, cells[i].column, names_[i], "value is not finite");
        }
      }
      cells_.push_back(v);
      cell_columns_.push_back(cells[i].column);
    }
    lines_.push_back(line_no);
  }
  if (in.bad()) {
    fail_at(path, 0, 0, "", "read error");
  }
  if (names_.empty()) {
    fail_at(path, 0, 0, "", "the file is empty (no header line)");
  }
}

int CsvTable::find(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

int CsvTable::require(const std::string& name) const {
  const int column = find(name);
  if (column < 0) {
    fail_at(path_, header_line_, 0, name, "missing column in the header");
  }
  return column;
}

double CsvTable::number(std::size_t row, int column) const {
  if (empty(row, column)) {
    fail(row, column, "empty cell, a number is needed");
  }
  return value(row, column);
}

std::vector<double> CsvTable::numbers(int column) const {
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < rows(); ++r) {
    out[r] = number(r, column);
  }
  return out;
}

void CsvTable::require_increasing(int column) const {
  for (std::size_t r = 1; r < rows(); ++r) {
    if (!(value(r, column) > value(r - 1, column))) {
      fail(r, column,
           "does not increase (" + std::to_string(value(r, column)) + " after " +
               std::to_string(value(r - 1, column)) + " on line " + std::to_string(line(r - 1)) +
               ")");
    }
  }
}

void CsvTable::fail(std::size_t row, int column, const std::string& what) const {
  fail_at(path_, lines_[row], cell_columns_[row * names_.size() + column], names_[column], what);
}

}  // namespace mrtsltp::report::detail
