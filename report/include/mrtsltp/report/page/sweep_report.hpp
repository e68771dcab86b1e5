// The report of a sweep (a scenario file with `sweep:`, docs/scenarios.md): every result figure of
// its variants (joint and tool errors in each frame, duration, residual vibration, settling time,
// torque ratio) plotted against each swept parameter with mjvFigure, one line per combination of
// the other parameters' values, and a table of every variant's values and figures (docs/scale.md,
// "Sweep reports"). A suite run writes it to OUTDIR/NAME/index.html with NAME the sweep's name,
// `mrtsltp merge` to OUT/NAME/; the suite's page links it.
#pragma once

#include <string>
#include <vector>

#include "mrtsltp/report/files/suite.hpp"
#include "mrtsltp/report/render/offscreen_context.hpp"

namespace mrtsltp::report {

// The variants of one sweep among a suite's results.
struct SweepVariants {
  std::string name;                   // the sweep's name (ScenarioResult::sweep)
  std::vector<std::string> keys;      // the swept keys, in the file's order
  std::vector<std::size_t> variants;  // indices into the results, in their order
};

// The sweeps among `results`, by name; a result outside a sweep is in none.
std::vector<SweepVariants> sweeps_in(const std::vector<ScenarioResult>& results);

// A result figure a sweep report plots: its key in ScenarioResult::figures, what it is with the
// unit it is shown in, and the factor from the figure's unit to that one.
struct SweepFigure {
  std::string key;
  std::string label;
  double scale = 1;
};
const std::vector<SweepFigure>& sweep_figures();

// Writes DIRECTORY/index.html and DIRECTORY/plots/FIGURE-vs-KEY.png for each figure and swept key
// with at least one line of two variants that have a value (characters a file name should not
// hold as '_'; a key with one value is not plotted against), each file atomically.
// `suite_directory` is the folder the results' directories are relative to (that of runs.json). A
// parameter whose values are all numbers is plotted against them; otherwise against their place in
// order of appearance, the x label saying which value each place is. Throws std::runtime_error when
// a plot cannot be rendered or a file written.
void write_sweep_report(OffscreenContext& context, const std::string& directory,
                        const std::string& suite_directory, const SweepVariants& sweep,
                        const std::vector<ScenarioResult>& results);

// The report of every sweep among `results` into SUITE_DIRECTORY/NAME/ (the results' directories
// relative to SUITE_DIRECTORY), with one rendering context for all, made only when there is a
// sweep. Returns the sweeps' names.
std::vector<std::string> write_sweep_reports(const std::string& suite_directory,
                                             const std::vector<ScenarioResult>& results);

}  // namespace mrtsltp::report
