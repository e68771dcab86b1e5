// `mrtsltp run SCENARIO.yaml|DIR... -o OUTDIR [-j N] [--shard I/N] [--no-render]` (docs/cli.md,
// docs/scale.md): runs scenarios end to end (controller, EtherCAT drives, MuJoCo physics), each
// writing summary.json, trajectory.csv, input.csv, drives.csv, junit.xml and its report. A suite
// (a folder, several files) runs each scenario in a worker process of this executable and writes
// runs.json, one junit.xml for the whole suite, each sweep's report and the suite's page. Exit 1
// when a threshold fails.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "baseline.hpp"
#include "commands.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/report/files/suite.hpp"
#include "mrtsltp/report/page/suite_page.hpp"
#include "mrtsltp/report/page/sweep_report.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/metrics/distinct_numbers.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"
#include "options.hpp"
#include "output_folder.hpp"
#include "run_scenario.hpp"
#include "scenario_files.hpp"
#include "shard.hpp"
#include "workers.hpp"

namespace mrtsltp::app {

namespace {

// Far above the processors of any machine this runs on; a suite never starts more workers than it
// has runs, so a large N costs nothing.
constexpr IntegerRange kJobsRange{0, 4096};
// 0-based; a sweep has at most 100 000 variants (docs/scenarios.md, "Sweeps").
constexpr IntegerRange kVariantRange{0, 99'999};

struct RunArguments {
  std::vector<std::string> inputs;
  std::string output;
  bool no_render = false;
  int jobs = 0;  // 0: the number of processors
  std::string shard;
  std::string baseline;
  std::vector<std::string> tolerances;
  bool worker = false;      // internal: one scenario of a suite, nothing on stdout
  std::size_t variant = 0;  // internal: with --worker, the sweep variant of the file
};

struct SuiteEntry {
  std::string file;
  std::size_t variant = 0;  // of a sweep; 0 otherwise
  sim::Scenario scenario;
};

// Loads and checks every file before anything runs: bad input exits 2 without partial results.
// A sweep is expanded into its variants, each checked alike. Two scenarios of one name would
// write into one folder, and so would a scenario named as a sweep (its report goes to
// OUTDIR/NAME/): refused, naming both files.
std::vector<SuiteEntry> load_suite(const std::vector<std::string>& inputs) {
  std::vector<SuiteEntry> suite;
  std::map<std::string, std::string> files;   // name -> the file it came from
  std::map<std::string, std::string> sweeps;  // sweep name -> its file
  for (const std::string& path : scenario_files(inputs)) {
    try {
      const std::size_t variants = sim::scenario_variant_count(path);
      for (std::size_t v = 0; v < variants; ++v) {
        SuiteEntry entry{path, v, sim::load_scenario(path, v)};
        sim::check_model(entry.scenario);
        sim::joint_input(entry.scenario);
        const auto [it, fresh] = files.emplace(entry.scenario.name, path);
        if (!fresh)
          throw UsageError(path + ": name: '" + entry.scenario.name + "' is also the name of " +
                           (it->second == path ? "another variant of the sweep" : it->second) +
                           " (each scenario writes OUTDIR/NAME/)");
        if (!entry.scenario.sweep_name.empty()) sweeps.emplace(entry.scenario.sweep_name, path);
        suite.push_back(std::move(entry));
      }
    } catch (const sim::ScenarioError& e) {
      throw UsageError(e.what());
    }
  }
  for (const auto& [name, path] : sweeps) {
    const auto it = files.find(name);
    if (it != files.end())
      throw UsageError(it->second + ": name: '" + name + "' is also the name of the sweep in " +
                       path + " (its report goes to OUTDIR/" + name + "/)");
  }
  return suite;
}

std::string format_number(const char* format, double v) {
  if (!std::isfinite(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// One line per scenario on stdout, each failed threshold (or the error) below it.
void print_result(const report::ScenarioResult& r) {
  char line[512];
  std::snprintf(
      line, sizeof line, "%s %-28s joint %s mrad  tcp %s mm  %s s  %s  x%s real time",
      r.passed ? "PASS" : "FAIL", r.scenario.c_str(),
      format_number("%.3g", report::figure(r, "max_joint_error_rad.overall") * 1e3).c_str(),
      format_number("%.3g", report::figure(r, "max_cartesian_error_mm")).c_str(),
      format_number("%.3f", report::figure(r, "duration_s")).c_str(), r.end.c_str(),
      format_number("%.0f", report::figure(r, "realtime_factor")).c_str());
  std::cout << line << "\n";
  for (const report::ThresholdOutcome& t : r.thresholds) {
    if (!t.passed) std::cout << "     " << t.name << ": " << t.detail << "\n";
  }
  if (!r.error.empty() && r.thresholds.empty()) std::cout << "     error: " << r.error << "\n";
  for (const report::FigureComparison& f : r.baseline.figures) {
    if (f.verdict == report::FigureComparison::Verdict::Same) continue;
    std::cout << "     ";
    if (f.verdict == report::FigureComparison::Verdict::Worse) {
      const auto [value, allowed] = sim::distinct_numbers(f.value, f.allowed);
      std::cout << "worse than the baseline: " << f.figure << " " << value << " > " << allowed
                << " allowed (baseline " << f.baseline << ")\n";
    } else {
      const auto [value, baseline] = sim::distinct_numbers(f.value, f.baseline);
      std::cout << "better than the baseline: " << f.figure << " " << value << " < " << baseline
                << "\n";
    }
  }
  if (r.baseline.missing) std::cout << "     not in the baseline\n";
  std::cout << std::flush;
}

// A scenario in this process: the single-file run, and each worker.
void run_single(const RunArguments& args, const sim::Scenario& scenario) {
  const ScenarioRunStatus status = run_scenario(scenario, args.output, !args.no_render);
  if (!args.worker) print_result(report::read_scenario_result(args.output, "."));
  if (!status.defect.empty()) throw std::runtime_error(status.defect);
  if (!status.passed) throw CheckFailed("1 of 1 scenarios failed");
}

// The result of a worker's run; a worker that left no summary.json (killed, crashed) gets one
// saying so, so that every scenario of the suite has its record.
report::ScenarioResult collect(const std::string& output, const std::string& name,
                               const WorkerEnd& end) {
  const std::string directory = output + "/" + name;
  try {
    return report::read_scenario_result(directory, name);
  } catch (const report::SuiteError& e) {
    const std::string message =
        "the run ended with " + end.describe() + " without its record (" + e.what() + ")";
    std::filesystem::create_directories(directory);
    report::write_error_summary(directory, name, message);
    return report::read_scenario_result(directory, name);
  }
}

void run_suite(const RunArguments& args, const std::vector<SuiteEntry>& suite,
               const std::optional<Baseline>& baseline) {
  std::vector<std::vector<std::string>> jobs;
  for (const SuiteEntry& e : suite) {
    std::vector<std::string> job = {"run",
                                    e.file,
                                    "-o",
                                    args.output + "/" + e.scenario.name,
                                    "--worker",
                                    "--variant",
                                    std::to_string(e.variant)};
    if (args.no_render) job.push_back("--no-render");
    jobs.push_back(job);
  }
  std::vector<std::optional<report::ScenarioResult>> results(suite.size());
  int defects = 0;
  // From here a SIGINT, SIGTERM or SIGHUP stops the suite: passed on to the workers, and the
  // suite's files written for what ran before this process ends by the signal.
  Interruption interruption;
  const int interrupted = run_workers(
      jobs, args.jobs > 0 ? args.jobs : processor_count(),
      [&](std::size_t i, const WorkerEnd& end) {
        results[i] = collect(args.output, suite[i].scenario.name, end);
        if (baseline) baseline->compare(*results[i]);
        // Exit 3 or a signal that was not the interruption: a defect of ours, reported once the
        // suite is complete.
        if ((end.signal != 0 && end.signal != interruption.signal()) || end.status > 2) ++defects;
        print_result(*results[i]);
        return !results[i]->ok();
      },
      interruption);
  std::vector<report::ScenarioResult> list;
  int failed = 0, not_run = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i]) {  // never started: the suite was interrupted first
      const std::string directory = args.output + "/" + suite[i].scenario.name;
      std::filesystem::create_directories(directory);
      report::write_error_summary(
          directory, suite[i].scenario.name,
          "not run: the suite was interrupted by " + WorkerEnd{0, interrupted}.describe());
      results[i] = report::read_scenario_result(directory, suite[i].scenario.name);
      ++not_run;
    }
    failed += !results[i]->ok();
    list.push_back(std::move(*results[i]));
  }
  io::write_file_atomic(args.output + "/runs.json", report::runs_json(list));
  io::write_file_atomic(args.output + "/junit.xml", report::suite_junit_xml("mrtsltp", list));
  // A sweep report that cannot be rendered is a defect of ours (exit 3), said once the suite's
  // other files are written.
  std::string sweep_error;
  if (!args.no_render && interrupted == 0) {
    try {
      report::write_sweep_reports(args.output, list);
    } catch (const std::exception& e) {
      sweep_error = std::string("sweep reports: ") + e.what();
    }
  }
  report::write_suite_page(args.output + "/index.html", "Suite " + args.output, list);
  std::cout << list.size() - failed << " passed, " << failed << " failed\n" << std::flush;
  if (interrupted != 0) {
    std::cerr << "mrtsltp: interrupted by " << WorkerEnd{0, interrupted}.describe() << ": "
              << not_run << " of " << list.size() << " scenarios not run\n";
    interruption.end_process_if_interrupted();
  }
  if (defects > 0)
    throw std::runtime_error(std::to_string(defects) +
                             " scenario runs ended with an internal error or a signal");
  if (!sweep_error.empty()) throw std::runtime_error(sweep_error);
  if (failed > 0)
    throw CheckFailed(std::to_string(failed) + " of " + std::to_string(list.size()) +
                      " scenarios failed");
}

void run(const RunArguments& args) {
  // A signal removes the temporary file of any output being written (docs/run-output.md,
  // "Interrupted runs"); a suite's parent takes the signals itself while its workers run.
  io::remove_temporaries_on_signal();
  if (args.worker) {  // one variant of one file, which the suite has checked already
    sim::Scenario scenario;
    try {
      // load_scenario takes a variant the file has (a caller's error otherwise, not the file's).
      const std::size_t variants = sim::scenario_variant_count(args.inputs.at(0));
      if (args.variant >= variants) {
        throw UsageError("--variant: " + std::to_string(args.variant) + " is not a variant of " +
                         args.inputs.at(0) + ", which has " + std::to_string(variants) + " (0 to " +
                         std::to_string(variants - 1) + ")");
      }
      scenario = sim::load_scenario(args.inputs.at(0), args.variant);
    } catch (const sim::ScenarioError& e) {
      throw UsageError(e.what());
    }
    prepare_output_folder(args.output, {});
    run_single(args, scenario);
    return;
  }
  std::vector<SuiteEntry> suite = load_suite(args.inputs);
  const bool single = args.inputs.size() == 1 && suite.size() == 1 &&
                      !std::filesystem::is_directory(args.inputs.front()) && args.shard.empty() &&
                      args.baseline.empty();
  std::optional<Baseline> baseline;
  if (!args.baseline.empty()) {
    baseline.emplace(args.baseline);
    for (const std::string& t : args.tolerances) baseline->set_tolerance(t);
  } else if (!args.tolerances.empty()) {
    throw UsageError("--tolerance: only with --baseline");
  }
  if (single) {
    prepare_output_folder(args.output, {});
    run_single(args, suite.front().scenario);
    return;
  }
  std::optional<Shard> shard =
      args.shard.empty() ? shard_from_environment() : std::optional<Shard>(parse_shard(args.shard));
  if (shard) {
    std::vector<SuiteEntry> part;
    for (SuiteEntry& e : suite) {
      if (shard_of(e.scenario.name, shard->count) == shard->index) part.push_back(std::move(e));
    }
    std::cerr << "mrtsltp: shard " << shard->index << "/" << shard->count << " (" << shard->source
              << "): " << part.size() << " of " << suite.size() << " scenarios\n";
    suite = std::move(part);
  }
  std::vector<std::string> names;  // the folders the suite writes: runs and sweep reports
  for (const SuiteEntry& e : suite) {
    names.push_back(e.scenario.name);
    if (!e.scenario.sweep_name.empty()) names.push_back(e.scenario.sweep_name);
  }
  prepare_output_folder(args.output, names);
  run_suite(args, suite, baseline);
}

}  // namespace

void add_run_command(CLI::App& root) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = root.add_subcommand(
      "run",
      "Run scenarios end to end (planner, controller, EtherCAT drives, MuJoCo) and write\n"
      "summary.json, trajectory.csv, input.csv, drives.csv, junit.xml and the report\n"
      "(docs/run-output.md).\n"
      "A folder runs every *.yaml in it, each into OUTDIR/NAME/ in its own worker process, and\n"
      "writes OUTDIR/runs.json and OUTDIR/junit.xml (docs/scale.md). Exit 1 if a threshold fails.");
  cmd->add_option("scenarios", args->inputs, "scenario files or folders of them")->required();
  cmd->add_option("-o,--output", args->output, "output directory")->required();
  cmd->add_flag("--no-render", args->no_render, "skip the plots, frames and HTML (fast CI)");
  add_integer_option(*cmd, "-j,--jobs", args->jobs, kJobsRange,
                     "worker processes for a suite (0: the processors)");
  cmd->add_option(
      "--shard", args->shard,
      "run only part I of N (1 <= I <= N) of the suite, by a hash of each name;\n"
      "without it, a Kubernetes Indexed Job or Slurm job array is used (docs/scale.md)");
  cmd->add_option("--baseline", args->baseline,
                  "compare each scenario's figures with the same-named run in this earlier\n"
                  "suite output (its runs.json); worse by more than the tolerance fails");
  cmd->add_option("--tolerance", args->tolerances,
                  "FIGURE=RELATIVE[,FLOOR]: how much worse FIGURE may get than the baseline\n"
                  "(default 0.1, with a floor per figure; docs/scale.md); repeatable");
  cmd->add_flag("--worker", args->worker, "internal: one scenario of a suite")->group("");
  add_integer_option(*cmd, "--variant", args->variant, kVariantRange,
                     "internal: with --worker, the sweep variant")
      ->group("");
  cmd->callback([args] { run(*args); });
}

}  // namespace mrtsltp::app
