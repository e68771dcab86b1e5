// The path section: exactly one source of positions. `joints` gives joint positions directly
// (inline or from a CSV next to the scenario), `paper_case` names one of the paper's cases, and
// `pieces` lists task-space lines and arcs for joint_input to interpolate and invert.
#include <cmath>

#include "joint_csv.hpp"
#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/robot/path.hpp"
#include "sections.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Joint positions outside table 1's ranges are out of the robot's reach however they are planned.
std::optional<std::string> range_violation(int axis, double q) {
  const robot::JointRange& range = robot::paper_robot().ranges[static_cast<std::size_t>(axis)];
  const double low = range.min_deg * kPi / 180, high = range.max_deg * kPi / 180;
  constexpr double kTolerance = 1e-9;  // as in_range()
  if (q >= low - kTolerance && q <= high + kTolerance) return std::nullopt;
  return "q" + std::to_string(axis + 1) + " = " + number_text(q) +
         " rad is outside the joint's range [" + number_text(low) + ", " + number_text(high) +
         "] rad (table 1)";
}

bool has_distinct_positions(const std::vector<Eigen::VectorXd>& positions) {
  for (const Eigen::VectorXd& q : positions) {
    if (q != positions.front()) return true;
  }
  return false;
}

void read_csv_joints(const Value& csv, const std::filesystem::path& directory, PathConfig& path) {
  path.joint_csv = resolve_file(csv, directory);
  // The reader checks each value as it reads it, so a range error names its line and column.
  io::PositionTable table =
      read_joint_csv(path.joint_csv, kAxes, kMaxPositions,
                     [](int j, double q) { return range_violation(j, q).value_or(""); });
  path.joints = std::move(table.waypoints);
}

void read_inline_joints(const Map& joints, PathConfig& path) {
  const Value positions = joints.require("positions");
  const std::vector<Value> rows = positions.list();
  for (const Value& row : rows) {
    Eigen::VectorXd q(kAxes);
    const std::vector<Value> values = row.list(kAxes);
    for (int j = 0; j < kAxes; ++j) {
      const Value& value = values[static_cast<std::size_t>(j)];
      q[j] = value.number();
      if (auto problem = range_violation(j, q[j])) value.fail(*problem);
    }
    path.joints.positions.push_back(q);
  }
  if (!has_distinct_positions(path.joints.positions)) {
    positions.fail("needs at least 2 distinct positions, got " + std::to_string(rows.size()) +
                   " position" + (rows.size() == 1 ? "" : "s") +
                   (rows.size() > 1 ? ", all equal" : ""));
  }
  if (const std::optional<Value> times = joints.get("times_s")) {
    for (const Value& t : times->list(rows.size())) {
      const double value = t.number();
      if (!path.joints.times.empty() && !(value > path.joints.times.back())) {
        t.fail("times must increase strictly, got " + t.text() + " after " +
               number_text(path.joints.times.back()));
      }
      path.joints.times.push_back(value);
    }
  }
}

void read_joints(const Value& value, const std::filesystem::path& directory, PathConfig& path) {
  const Map joints = value.map({"csv", "positions", "times_s"});
  if (const std::optional<Value> csv = joints.get("csv")) {
    for (const char* inline_key : {"positions", "times_s"}) {
      if (auto v = joints.get(inline_key))
        v->fail("give either csv (with its own t column) or positions");
    }
    read_csv_joints(*csv, directory, path);
  } else {
    read_inline_joints(joints, path);
  }
}

}  // namespace

PathConfig read_path(const Value& section, const std::filesystem::path& directory) {
  const Map map = section.map({"joints", "paper_case", "pieces", "rough_period_s", "ik_seed_rad"});
  const auto sources = map.present({"joints", "paper_case", "pieces"});
  if (sources.empty()) section.fail("needs one of joints, paper_case or pieces");
  if (sources.size() > 1)
    sources[1].second.fail("a path has one source; " + sources[0].first + " is given too");
  const std::string source = sources[0].first;
  if (source != "pieces") {
    for (const char* key : {"rough_period_s", "ik_seed_rad"}) {
      if (auto v = map.get(key)) v->fail("only used with pieces");
    }
  }
  PathConfig path;
  if (source == "joints") {
    path.source = PathConfig::Source::Joints;
    read_joints(map.require("joints"), directory, path);
  } else if (source == "paper_case") {
    path.source = PathConfig::Source::PaperCase;
    path.paper_case = map.require("paper_case").choice(robot::paper_case_names());
  } else {
    path.source = PathConfig::Source::TaskSpace;
    if (auto v = map.get("rough_period_s")) path.rough_period_s = v->positive();
    if (auto v = map.get("ik_seed_rad")) {
      const std::vector<double> seed = v->numbers(kAxes);
      path.ik_seed = robot::Vector6d::Map(seed.data());
    }
    path.pieces = read_pieces(map.require("pieces"), path.rough_period_s);
  }
  return path;
}

}  // namespace mrtsltp::sim::scenario_detail
