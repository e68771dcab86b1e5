// `mrtsltp run ... --baseline PREV_OUT` (docs/scale.md, "Baselines"): each scenario's figures held
// against those of the run of the same name in an earlier suite's runs.json. A figure is worse
// when it exceeds the baseline's by more than max(relative * |baseline|, floor); lower is better
// for every figure compared (errors, durations, lost frames, and whatever summary.json gains).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mrtsltp/report/files/suite.hpp"

namespace mrtsltp::app {

struct Tolerance {
  double relative = 0.10;
  double floor = 0;  // in the figure's unit
};

class Baseline {
 public:
  // PREV_OUT: a suite's output folder (its runs.json is read) or a runs.json. Throws UsageError
  // naming --baseline for a missing or malformed file.
  explicit Baseline(const std::string& previous);

  // `--tolerance FIGURE=RELATIVE[,FLOOR]`, e.g. "duration_s=0.05,0.002"; throws UsageError,
  // also for a FIGURE the comparison does not know.
  void set_tolerance(const std::string& option);

  // Fills result.baseline; a scenario the baseline lacks is marked missing (not a failure).
  void compare(report::ScenarioResult& result) const;

  // The tolerance of a figure: --tolerance, else the built-in floor with 10 %.
  Tolerance tolerance(const std::string& figure) const;

 private:
  void check_figure_name(const std::string& figure) const;

  std::string with_;
  std::map<std::string, report::ScenarioResult> runs_;
  std::map<std::string, Tolerance> tolerances_;
};

}  // namespace mrtsltp::app
