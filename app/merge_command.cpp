// `mrtsltp merge OUT RUN_DIR... [--no-render]` (docs/scale.md): the outputs of several suite runs
// (the shards of one suite) as one: OUT/runs.json, OUT/junit.xml, each sweep's report in OUT/NAME/
// and OUT/index.html, the runs left where they are and linked by relative paths. Every scenario
// must come from exactly one of the runs.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/report/files/suite.hpp"
#include "mrtsltp/report/page/suite_page.hpp"
#include "mrtsltp/report/page/sweep_report.hpp"
#include "output_folder.hpp"

namespace mrtsltp::app {

namespace {

namespace fs = std::filesystem;

struct MergeArguments {
  std::string output;
  std::vector<std::string> runs;
  bool no_render = false;
};

void merge(const MergeArguments& args) {
  std::error_code error;
  // Absolute first: weakly_canonical leaves a relative path that does not exist yet relative.
  const fs::path out =
      fs::weakly_canonical(fs::absolute(args.output.empty() ? "." : args.output), error);
  std::vector<report::ScenarioResult> merged;
  std::map<std::string, std::string> origin;  // scenario -> the runs.json it came from
  std::map<fs::path, std::string> given;      // run folder -> as given
  for (const std::string& run : args.runs) {
    const fs::path folder = fs::weakly_canonical(fs::absolute(run), error);
    if (!given.emplace(folder, run).second)
      throw UsageError(run + ": given twice (as " + given[folder] + ")");
    if (!args.output.empty() && folder == out)
      throw UsageError(run + ": is OUT itself; merge into another folder");
    const std::string runs_json = run + "/runs.json";
    if (!fs::is_regular_file(runs_json))
      throw UsageError(run + ": no runs.json (give the OUTDIR of `mrtsltp run DIR`)");
    std::vector<report::ScenarioResult> results;
    try {
      results = report::read_runs_json(runs_json);
    } catch (const report::SuiteError& e) {
      throw UsageError(e.what());
    }
    for (report::ScenarioResult& r : results) {
      const auto [it, fresh] = origin.emplace(r.scenario, runs_json);
      if (!fresh)
        throw UsageError(runs_json + ": scenario '" + r.scenario + "' is also in " + it->second +
                         ": the runs overlap (the same shard twice, or shards of different "
                         "counts?)");
      r.directory = fs::relative(folder / r.directory, out).generic_string();
      merged.push_back(std::move(r));
    }
  }
  std::vector<std::string> sweeps;  // the folders of their reports
  for (const report::SweepVariants& s : report::sweeps_in(merged)) sweeps.push_back(s.name);
  prepare_output_folder(args.output, args.no_render ? std::vector<std::string>() : sweeps, "OUT");
  std::sort(merged.begin(), merged.end(),
            [](const auto& a, const auto& b) { return a.scenario < b.scenario; });
  io::write_file_atomic(args.output + "/runs.json", report::runs_json(merged));
  io::write_file_atomic(args.output + "/junit.xml", report::suite_junit_xml("mrtsltp", merged));
  // Each sweep's report over all its variants, wherever they ran (a defect of ours if it fails:
  // exit 3, said once the other files are written).
  std::string sweep_error;
  if (!args.no_render) {
    try {
      report::write_sweep_reports(args.output, merged);
    } catch (const std::exception& e) {
      sweep_error = std::string("sweep reports: ") + e.what();
    }
  }
  report::write_suite_page(args.output + "/index.html",
                           "Suite of " + std::to_string(args.runs.size()) + " runs merged", merged);
  const auto failed = std::count_if(merged.begin(), merged.end(),
                                    [](const report::ScenarioResult& r) { return !r.ok(); });
  std::cout << "merged " << merged.size() << " scenarios from " << args.runs.size()
            << " runs: " << merged.size() - static_cast<std::size_t>(failed) << " passed, "
            << failed << " failed\n";
  if (!sweep_error.empty()) throw std::runtime_error(sweep_error);
  if (failed > 0)
    throw CheckFailed(std::to_string(failed) + " of " + std::to_string(merged.size()) +
                      " scenarios failed");
}

}  // namespace

void add_merge_command(CLI::App& root) {
  auto args = std::make_shared<MergeArguments>();
  CLI::App* cmd = root.add_subcommand(
      "merge",
      "Merge the outputs of suite runs (e.g. the shards of one suite) into OUT: one runs.json,\n"
      "one junit.xml and the suite's index.html (docs/scale.md). Exit 1 if a scenario failed.");
  cmd->add_option("out", args->output, "the folder for the merged files")->required();
  cmd->add_option("run_dirs", args->runs, "the OUTDIRs of `mrtsltp run DIR`")->required();
  cmd->add_flag("--no-render", args->no_render,
                "write no sweep reports (their plots are the only rendering a merge does)");
  cmd->callback([args] { merge(*args); });
}

}  // namespace mrtsltp::app
