// `mrtsltp check SCENARIO.yaml|DIR...` (docs/cli.md): validates scenario files without running
// them: schema, ranges, files, and reachability (the path is interpolated and inverted as `run`
// would). Prints one `ok:` line per good file; exit 2 if any is not.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "exit_status.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"
#include "scenario_files.hpp"

namespace mrtsltp::app {

namespace {

std::string describe_input(const planner::Waypoints& input) {
  std::ostringstream out;
  out << input.positions.size() << " positions, ";
  if (input.times.empty()) {
    out << "unlimited feed";
  } else {
    out << input.times.back() - input.times.front() << " s of input";
  }
  return out.str();
}

void check(const std::vector<std::string>& inputs) {
  std::vector<std::string> errors;
  for (const std::string& path : scenario_files(inputs)) {
    try {
      const std::size_t variants = sim::scenario_variant_count(path);  // a sweep: every one
      for (std::size_t v = 0; v < variants; ++v) {
        const sim::Scenario scenario = sim::load_scenario(path, v);
        sim::check_model(scenario);
        const std::string input = describe_input(sim::joint_input(scenario));
        std::cout << "ok: " << scenario.name << " (" << input << ")\n";
      }
    } catch (const sim::ScenarioError& e) {
      errors.push_back(e.what());
    }
  }
  if (errors.empty()) return;
  // Every bad file gets its one line, in main()'s format for the last one, which it prints.
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) print_error(errors[i]);
  throw UsageError(errors.back());
}

}  // namespace

void add_check_command(CLI::App& root) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = root.add_subcommand(
      "check",
      "Validate scenario files without running them: keys, types, ranges, referenced files and\n"
      "reachability of the path (docs/scenarios.md). A folder checks every *.yaml in it.\n"
      "Prints 'ok: NAME (N positions, D s of input)' per good file; exit 2 if any is bad.");
  cmd->add_option("scenarios", *inputs, "scenario files or folders of them")->required();
  cmd->callback([inputs] { check(*inputs); });
}

}  // namespace mrtsltp::app
