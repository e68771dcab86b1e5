// `mrtsltp path CASE -o OUTPUT.csv`: the paper's task-space cases (sections 4.3 and 5.2) rough-
// interpolated and converted to joint positions by inverse kinematics: the planner's input Q, as
// a CSV that `mrtsltp plan` reads (t gives the paper's feed: distance / rough period).
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/io/csv_rows.hpp"
#include "mrtsltp/robot/path.hpp"

namespace mrtsltp::app {

namespace {

void run_path(const std::string& name, const std::string& output) {
  planner::Waypoints path;
  try {
    path = robot::paper_joint_path(name);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  io::AtomicFile file(output);
  std::ostream& out = file.stream();
  out << "t,q1,q2,q3,q4,q5,q6\n";
  for (std::size_t i = 0; i < path.positions.size(); ++i)
    io::write_row(out, path.times[i], path.positions[i]);
  file.commit();
}

}  // namespace

void add_path_command(CLI::App& root) {
  auto name = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  std::string cases;
  for (const std::string& c : robot::paper_case_names()) cases += (cases.empty() ? "" : ", ") + c;
  CLI::App* cmd = root.add_subcommand(
      "path",
      "Write one of the paper's cases as joint positions (IK of the rough interpolation): " +
          cases);
  cmd->add_option("case", *name, "case name: " + cases)->required();
  cmd->add_option("-o,--output", *output, "output CSV t,q1..q6 (radians), input of `mrtsltp plan`")
      ->required();
  cmd->callback([name, output] { run_path(*name, *output); });
}

}  // namespace mrtsltp::app
