// `mrtsltp report RUN_DIR`: re-renders the report of a run (plots/*.png, frames/*.png, index.html)
// from the files `mrtsltp run` left there (trajectory.csv, input.csv, summary.json; see
// docs/run-output.md), e.g. after a run with --no-render or with a newer version of the report.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "mrtsltp/report/page/run_report.hpp"

namespace mrtsltp::app {

namespace {

void render(const std::string& run_dir) {
  if (!std::filesystem::is_directory(run_dir)) {
    throw UsageError(run_dir + ": not a directory (give the OUTDIR of `mrtsltp run`)");
  }
  try {
    report::render_run_report(run_dir);
  } catch (const report::RunReportError& e) {
    throw UsageError(e.what());  // a missing or malformed run file: the message names it
  }
  std::cout << "report: " << (std::filesystem::path(run_dir) / "index.html").string() << "\n";
}

}  // namespace

void add_report_command(CLI::App& root) {
  auto run_dir = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand(
      "report",
      "Re-render the report of a run from its trajectory.csv, input.csv and summary.json:\n"
      "plots/*.png, frames/*.png and index.html in the same directory.");
  cmd->add_option("run_dir", *run_dir, "the OUTDIR of `mrtsltp run`")->required();
  cmd->callback([run_dir] { render(*run_dir); });
}

}  // namespace mrtsltp::app
