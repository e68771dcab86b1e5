// Writes the machine-readable results of a run (docs/run-output.md): summary.json,
// trajectory.csv, input.csv and junit.xml, each completely or not at all.
#pragma once

#include <string>

#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/metrics/run_metrics.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::report {

struct RunOutput {
  const sim::Scenario& scenario;
  const planner::Waypoints& input;
  const sim::RunRecord& record;
  const sim::RunMetrics& metrics;
  std::vector<double> frame_times_s;  // when the report renders frames; empty: the run has none
};

// Creates `directory` if needed. Throws std::runtime_error naming the file on an I/O error.
void write_run_output(const std::string& directory, const RunOutput& run);

// The summary as JSON text (also what `mrtsltp run` prints for a folder's table).
std::string summary_json(const RunOutput& run);

}  // namespace mrtsltp::report
