// A numeric CSV with a header line, as the run files are written: comma-separated, no quoting.
// Cells may be empty (input.csv leaves `t` empty for an unlimited feed); anything else must be a
// finite number. Errors name the file, line, column and field.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace mrtsltp::report::detail {

// "PATH:LINE:COLUMN: field 'NAME': what" (line, column, field left out when 0 or empty).
[[noreturn]] void fail_at(const std::string& path, int line, int column, const std::string& field,
                          const std::string& what);

class CsvTable {
 public:
  // Reads the whole file. Blank lines are skipped; every other row must have as many cells as
  // the header.
  explicit CsvTable(const std::string& path);

  std::size_t rows() const { return lines_.size(); }
  int line(std::size_t row) const { return lines_[row]; }

  // Index of the column named `name`, or -1.
  int find(const std::string& name) const;
  // Like find, but throws naming the file and the missing column.
  int require(const std::string& name) const;

  // The cell's value; NaN when empty.
  double value(std::size_t row, int column) const { return cells_[row * names_.size() + column]; }
  bool empty(std::size_t row, int column) const { return std::isnan(value(row, column)); }
  // Throws naming the cell unless it holds a number.
  double number(std::size_t row, int column) const;
  // The column as numbers, all cells filled.
  std::vector<double> numbers(int column) const;

  // Throws naming the first row whose value in `column` does not exceed the previous one.
  void require_increasing(int column) const;

  [[noreturn]] void fail(std::size_t row, int column, const std::string& what) const;

 private:
  std::string path_;
  std::vector<std::string> names_;
  int header_line_ = 0;
  std::vector<double> cells_;      // row-major; NaN for an empty cell
  std::vector<int> lines_;         // file line of each row, 1-based
  std::vector<int> cell_columns_;  // row-major, 1-based character column of each cell
};

}  // namespace mrtsltp::report::detail
