// `mrtsltp check SCENARIO.yaml|DIR...` (docs/cli.md): validates scenario files without running
// them: schema, ranges, files, reachability (the path is interpolated and inverted as `run`
// would) and the robot model. Prints one `ok:` line per good file; exit 2 if any is not.
// Both executables carry it, with their own way of checking a model (commands.hpp).
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "exit_status.hpp"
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

// Checks every file; prints nothing and returns false as soon as a model cannot be checked here.
bool check(const std::vector<std::string>& inputs, const ModelCheck& check_model) {
  std::vector<std::string> good, errors;
  for (const std::string& path : scenario_files(inputs)) {
    try {
      const std::size_t variants = sim::scenario_variant_count(path);  // a sweep: every one
      for (std::size_t v = 0; v < variants; ++v) {
        const sim::Scenario scenario = sim::load_scenario(path, v);
        if (!check_model(scenario)) return false;
        const std::string input = describe_input(sim::joint_input(scenario));
        good.push_back("ok: " + scenario.name + " (" + input + ")\n");
      }
    } catch (const sim::ScenarioError& e) {
      errors.push_back(e.what());
    }
  }
  for (const std::string& line : good) std::cout << line;
  if (errors.empty()) return true;
  // Every bad file gets its one line, in main()'s format for the last one, which it prints.
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) print_error(errors[i]);
  throw UsageError(errors.back());
}

}  // namespace

void add_check_command(CLI::App& root, ModelCheck check_model, bool& needs_simulation) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = root.add_subcommand(
      "check",
      "Validate scenario files without running them: keys, types, ranges, referenced files,\n"
      "reachability of the path and the robot model (docs/scenarios.md). A folder checks every\n"
      "*.yaml in it. Prints 'ok: NAME (N positions, D s of input)' per good file; exit 2 if any\n"
      "is bad.");
  cmd->add_option("scenarios", *inputs, "scenario files or folders of them")->required();
  cmd->callback([inputs, check_model, &needs_simulation] {
    needs_simulation = !check(*inputs, check_model);
  });
}

}  // namespace mrtsltp::app
