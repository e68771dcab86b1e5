#include "baseline.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include "commands.hpp"
#include "mrtsltp/io/suggestion.hpp"
#include "options.hpp"

namespace mrtsltp::app {

namespace {

// Figures that are not the quality of a run: wall-clock times (they vary with the machine's load),
// counts that are settings or bookkeeping rather than outcomes, and how much of its velocity and
// acceleration limits the preset uses (more is not worse: a faster run uses more; the duration
// says whether it got slower).
const std::set<std::string> kNotCompared = {
    "wall_s",          "realtime_factor",       "planner.plan_us_median", "planner.plan_us_max",
    "planner.replans", "bus.round_trip_cycles", "max_vel_ratio",          "max_acc_ratio"};

// The absolute floors (docs/scale.md): about 1 % of the tightest thresholds of the bundled
// scenarios (1 mrad, 0.06 mm), and two control cycles for a duration (a run's end is found in
// whole 1 ms cycles). A figure not listed has floor 0: only the relative tolerance applies.
const std::map<std::string, double> kFloors = {{"max_joint_error_rad.overall", 1e-5},
                                               {"max_cartesian_error_mm", 0.001},
                                               {"duration_s", 0.002}};

// A relative tolerance or a floor: a finite number >= 0, spelt as every number of the command
// line (read_decimal).
bool read_non_negative(const std::string& text, double& value) {
  value = read_decimal(text);
  return std::isfinite(value) && value >= 0;
}

}  // namespace

Baseline::Baseline(const std::string& previous) : with_(previous) {
  const std::string path = std::filesystem::is_directory(previous)
                               ? (std::filesystem::path(previous) / "runs.json").string()
                               : previous;
  if (!std::filesystem::is_regular_file(path))
    throw UsageError("--baseline: '" + previous + "': no runs.json there");
  try {
    for (report::ScenarioResult& r : report::read_runs_json(path)) runs_[r.scenario] = r;
  } catch (const report::SuiteError& e) {
    throw UsageError(std::string("--baseline: ") + e.what());
  }
}

void Baseline::set_tolerance(const std::string& option) {
  const std::size_t equals = option.find('=');
  const std::size_t comma = option.find(',', equals == std::string::npos ? 0 : equals);
  Tolerance t;
  const bool good =
      equals != std::string::npos && equals > 0 &&
      read_non_negative(option.substr(equals + 1, comma == std::string::npos ? std::string::npos
                                                                             : comma - equals - 1),
                        t.relative) &&
      (comma == std::string::npos || read_non_negative(option.substr(comma + 1), t.floor));
  if (!good)
    throw UsageError(
        "--tolerance: '" + option +
        "' is not FIGURE=RELATIVE[,FLOOR] with numbers >= 0, e.g. duration_s=0.05,0.002");
  const std::string figure = option.substr(0, equals);
  check_figure_name(figure);
  tolerances_[figure] = t;
}

// A tolerance for a figure the comparison never looks at would be silently without effect (a
// typo such as `max_jont`): the figures compared are those of the baseline's runs, less
// kNotCompared.
void Baseline::check_figure_name(const std::string& figure) const {
  if (kNotCompared.count(figure))
    throw UsageError("--tolerance: '" + figure +
                     "' is not compared with the baseline (a wall-clock time, a setting or a "
                     "ratio of the limits used; docs/scale.md, \"Baselines\")");
  std::set<std::string> known;
  for (const auto& [name, run] : runs_) {
    for (const auto& [key, value] : run.figures) {
      if (!kNotCompared.count(key)) known.insert(key);
    }
  }
  if (known.count(figure)) return;
  // The suggestion as the scenario loader makes it (the list is too long for one message line).
  throw UsageError("--tolerance: '" + figure + "' is not a figure the baseline compares" +
                   io::did_you_mean(figure, {known.begin(), known.end()}) + " (its " +
                   std::to_string(known.size()) +
                   " figures are the keys of \"figures\" in its runs.json)");
}

Tolerance Baseline::tolerance(const std::string& figure) const {
  if (const auto it = tolerances_.find(figure); it != tolerances_.end()) return it->second;
  Tolerance t;
  if (const auto it = kFloors.find(figure); it != kFloors.end()) t.floor = it->second;
  return t;
}

void Baseline::compare(report::ScenarioResult& result) const {
  result.baseline = {};
  result.baseline.with = with_;
  const auto it = runs_.find(result.scenario);
  if (it == runs_.end()) {
    result.baseline.missing = true;
    return;
  }
  result.baseline.compared = true;
  for (const auto& [key, old] : it->second.figures) {
    if (kNotCompared.count(key) || !std::isfinite(old)) continue;
    const double value = report::figure(result, key);
    if (!std::isfinite(value)) continue;
    const Tolerance t = tolerance(key);
    const double margin = std::max(t.relative * std::abs(old), t.floor);
    report::FigureComparison c{key, old, value, old + margin,
                               report::FigureComparison::Verdict::Same};
    if (value > old + margin) {
      c.verdict = report::FigureComparison::Verdict::Worse;
    } else if (value < old - margin) {
      c.verdict = report::FigureComparison::Verdict::Better;
    }
    result.baseline.figures.push_back(c);
  }
}

}  // namespace mrtsltp::app
