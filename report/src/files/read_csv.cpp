// Readers of trajectory.csv and input.csv (docs/run-output.md).
#include <string>

#include "csv_table.hpp"
#include "run_data.hpp"

namespace mrtsltp::report::detail {

namespace {

std::string axis_name(const std::string& prefix, int axis) {
  return prefix + std::to_string(axis + 1);
}

}  // namespace

RunTrajectory read_trajectory_csv(const std::string& path) {
  const CsvTable csv(path);
  // Columns are found by name: extra columns are a compatible extension and are ignored.
  const int t = csv.require("t");
  RunTrajectory traj;
  traj.t = csv.numbers(t);
  for (int j = 0; j < kAxes; ++j) {
    traj.cmd_q[j] = csv.numbers(csv.require(axis_name("cmd_q", j)));
    traj.act_q[j] = csv.numbers(csv.require(axis_name("act_q", j)));
  }
  const char* xyz[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    traj.cmd_xyz[k] = csv.numbers(csv.require(std::string("cmd_") + xyz[k]));
    traj.act_xyz[k] = csv.numbers(csv.require(std::string("act_") + xyz[k]));
  }
  if (csv.rows() < 2) {
    fail_at(path, 0, 0, "",
            "needs at least 2 rows (control cycles), has " + std::to_string(csv.rows()));
  }
  csv.require_increasing(t);
  // The other frames: all of these columns, or none (a file written before them).
  if (csv.find("preset_q1") < 0) {
    return traj;
  }
  for (int j = 0; j < kAxes; ++j) {
    traj.preset_q[j] = csv.numbers(csv.require(axis_name("preset_q", j)));
    traj.torque[j] = csv.numbers(csv.require(axis_name("torque", j)));
  }
  for (int k = 0; k < 3; ++k) {
    traj.preset_xyz[k] = csv.numbers(csv.require(std::string("preset_") + xyz[k]));
    traj.load_xyz[k] = csv.numbers(csv.require(std::string("load_") + xyz[k]));
  }
  for (auto [name, column] : {std::pair{"preset_contour_mm", &traj.preset_contour_mm},
                              std::pair{"contour_mm", &traj.contour_mm}}) {
    const int c = csv.require(name);
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      column->push_back(csv.value(r, c));  // empty: NaN, not measured
    }
  }
  return traj;
}

RunInput read_input_csv(const std::string& path) {
  const CsvTable csv(path);
  RunInput input;
  for (int j = 0; j < kAxes; ++j) {
    input.q[j] = csv.numbers(csv.require(axis_name("q", j)));
  }
  if (csv.rows() < 2) {
    fail_at(path, 0, 0, "", "needs at least 2 rows (positions), has " + std::to_string(csv.rows()));
  }
  // `t` is either absent or empty on every row (unlimited feed), or given on every row.
  const int t = csv.find("t");
  if (t >= 0 && !csv.empty(0, t)) {
    input.t = csv.numbers(t);
    csv.require_increasing(t);
  } else if (t >= 0) {
    for (std::size_t r = 1; r < csv.rows(); ++r) {
      if (!csv.empty(r, t)) {
        csv.fail(r, t, "a time on some rows only: give t on every row or on none");
      }
    }
  }
  return input;
}

}  // namespace mrtsltp::report::detail
