#include "joint_csv.hpp"

#include <filesystem>
#include <fstream>

#include "mrtsltp/io/input_file.hpp"
#include "mrtsltp/io/position_table.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

#include "yaml.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

// A file this large is not a path of at most max_rows rows; refusing it early keeps a stray
// binary from being read into memory line by line.
constexpr std::uintmax_t kMaxFileBytes = 256u << 20;

}  // namespace

io::PositionTable read_joint_csv(
    const std::string& path, int axes, std::size_t max_rows,
    const std::function<std::string(int axis, double value)>& check_position) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kMaxFileBytes) fail(path, 0, 0, "", "the file is larger than 256 MiB");
  std::ifstream in;
  try {
    in = io::open_input_file(path);
  } catch (const io::FileError& e) {
    throw ScenarioError(e.what());
  }
  io::PositionTableRules rules;
  rules.axes = axes;
  rules.feeds_allowed = false;  // a scenario's path carries times only (PathConfig::joints)
  rules.max_rows = max_rows;
  rules.check_position = check_position;
  try {
    return io::read_position_table(in, path, rules);
  } catch (const io::PositionTableError& e) {
    throw ScenarioError(e.what());
  }
}

}  // namespace mrtsltp::sim::scenario_detail
