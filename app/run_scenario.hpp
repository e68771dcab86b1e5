// One scenario run in this process (`mrtsltp run FILE`, and each worker of a suite): simulate,
// write its record (docs/run-output.md), render its report. A failure once the run has started
// still leaves the whole record: summary.json says `end: error` with the message.
#pragma once

#include <string>

#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::app {

struct ScenarioRunStatus {
  bool passed = false;
  // A defect of ours (an exception that is not a std::runtime_error in the simulation, or the
  // report failing to render a complete record): the record is written, the message says what.
  std::string defect;
};

ScenarioRunStatus run_scenario(const sim::Scenario& scenario, const std::string& directory,
                               bool render);

}  // namespace mrtsltp::app
