// `mrtsltp run SCENARIO.yaml|DIR... -o OUTDIR [--no-render]` (docs/cli.md): runs scenarios end
// to end (controller, EtherCAT drives, MuJoCo physics), writes summary.json, trajectory.csv,
// input.csv, drives.csv, junit.xml and the report, and exits 1 when a threshold fails.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/report/files/run_output.hpp"
#include "mrtsltp/report/page/run_report.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/metrics/run_metrics.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"
#include "scenario_files.hpp"

namespace mrtsltp::app {

namespace {

struct RunArguments {
  std::vector<std::string> inputs;
  std::string output;
  bool no_render = false;
};

// Six instants evenly over the run, or the scenario's own.
std::vector<double> frame_times(const sim::Scenario& scenario, double duration) {
  if (!scenario.render.frame_times_s.empty()) return scenario.render.frame_times_s;
  std::vector<double> t;
  for (int i = 0; i < 6; ++i) t.push_back(duration * i / 5);
  return t;
}

struct Outcome {
  std::string name, directory;
  bool passed = false;
};

Outcome run_one(const sim::Scenario& scenario, const std::string& directory, bool render,
                bool progress) {
  if (progress) std::cerr << "running " << scenario.name << " ..." << std::flush;
  const planner::Waypoints input = sim::joint_input(scenario);
  const sim::RunRecord record = sim::simulate(scenario, input);
  const sim::RunMetrics metrics = sim::evaluate(scenario, record);
  report::write_run_output(
      directory, {scenario, input, record, metrics, frame_times(scenario, record.duration_s)});
  double render_s = 0;
  if (render && scenario.render.enabled) {
    const auto start = std::chrono::steady_clock::now();
    report::RunReportOptions options;
    options.frame_width = scenario.render.width;
    options.frame_height = scenario.render.height;
    report::render_run_report(directory, options);
    render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  if (progress) std::cerr << "\r";
  char line[256];
  std::snprintf(
      line, sizeof line, "%s %-28s joint %.3g mrad  tcp %.3g mm  %.3f s  %s  x%.0f real time%s",
      metrics.passed ? "PASS" : "FAIL", scenario.name.c_str(),
      metrics.max_joint_error_overall_rad * 1e3, metrics.max_cartesian_error_mm, record.duration_s,
      sim::run_end_name(record.end),
      record.wall_s > 0 ? record.t.size() * scenario.planner.options.period / record.wall_s : 0.0,
      render_s > 0 ? (", report " + std::to_string(render_s).substr(0, 4) + " s").c_str() : "");
  std::cout << line << "\n";
  for (const auto& t : metrics.thresholds) {
    if (!t.passed) std::cout << "     " << t.name << ": " << t.detail << "\n";
  }
  return {scenario.name, directory, metrics.passed};
}

void run(const RunArguments& args) {
  // Every file is validated before anything runs: bad input exits 2 without partial results.
  std::vector<sim::Scenario> scenarios;
  for (const std::string& path : scenario_files(args.inputs)) {
    try {
      scenarios.push_back(sim::load_scenario(path));
      sim::joint_input(scenarios.back());
    } catch (const sim::ScenarioError& e) {
      throw UsageError(e.what());
    }
  }
  const bool single = scenarios.size() == 1 && !std::filesystem::is_directory(args.inputs.front());
  const bool progress = ::isatty(STDERR_FILENO);
  std::vector<Outcome> outcomes;
  for (const sim::Scenario& s : scenarios) {
    const std::string directory = single ? args.output : args.output + "/" + s.name;
    try {
      outcomes.push_back(run_one(s, directory, !args.no_render, progress));
    } catch (const report::RunReportError& e) {
      throw std::runtime_error(std::string("report of ") + s.name + ": " + e.what());
    }
  }
  int failed = 0;
  for (const Outcome& o : outcomes) failed += !o.passed;
  if (!single) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Outcome& o : outcomes) {
      list.push_back({{"scenario", o.name}, {"passed", o.passed}, {"directory", o.name}});
    }
    io::write_file_atomic(args.output + "/runs.json", list.dump(2) + "\n");
    std::cout << outcomes.size() - failed << " passed, " << failed << " failed\n";
  }
  if (failed > 0)
    throw CheckFailed(std::to_string(failed) + " of " + std::to_string(outcomes.size()) +
                      " scenarios failed");
}

}  // namespace

void add_run_command(CLI::App& root) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = root.add_subcommand(
      "run",
      "Run scenarios end to end (planner, controller, EtherCAT drives, MuJoCo) and write\n"
      "summary.json, trajectory.csv, input.csv, drives.csv, junit.xml and the report\n"
      "(docs/run-output.md).\n"
      "A folder runs every *.yaml in it, each into OUTDIR/NAME/. Exit 1 if a threshold fails.");
  cmd->add_option("scenarios", args->inputs, "scenario files or folders of them")->required();
  cmd->add_option("-o,--output", args->output, "output directory")->required();
  cmd->add_flag("--no-render", args->no_render, "skip the plots, frames and HTML (fast CI)");
  cmd->callback([args] { run(*args); });
}

}  // namespace mrtsltp::app
