// The results of a suite (a folder run, a sweep, shards merged) in memory and in its two files,
// runs.json and junit.xml (docs/scale.md): one entry per scenario, taken from the summary.json its
// run wrote. runs.json holds everything the suite's page, `mrtsltp merge` and `--baseline` need,
// so a baseline is one small file.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mrtsltp::report {

// A suite file or a summary.json that cannot be read: "PATH: what".
class SuiteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ThresholdOutcome {
  std::string name;
  double value = 0, limit = 0;  // NaN for the checks that are not numbers
  bool passed = false;
  std::string detail;
};

// One figure held against the baseline's (docs/scale.md, "Baselines").
struct FigureComparison {
  enum class Verdict { Worse, Better, Same };
  std::string figure;  // its key in ScenarioResult::figures
  double baseline = 0, value = 0;
  double allowed = 0;  // the largest value that is not worse: baseline + max(relative, floor)
  Verdict verdict = Verdict::Same;
};

struct BaselineResult {
  bool compared = false;  // false: no --baseline, or none of that name in it
  std::string with;       // the baseline's runs.json, as given
  bool missing = false;   // a baseline was given but had no run of this name
  std::vector<FigureComparison> figures;
  bool worse() const;
};

struct ScenarioResult {
  std::string scenario;
  std::string directory;  // the run's folder, relative to the folder of runs.json
  bool passed = false;
  std::string end;    // summary.json's "end"; "error" when the run wrote no summary
  std::string error;  // why the run stopped with an error, empty otherwise
  // Sweep variants: the swept keys and the values of this grid point, as YAML text, and the name
  // of the sweep (the file's scenario name) they belong to; both empty for a plain scenario.
  std::vector<std::pair<std::string, std::string>> variant;
  std::string sweep;
  std::map<std::string, double> figures;  // every number of summary.json by dotted key
  std::vector<ThresholdOutcome> thresholds;
  BaselineResult baseline;
  // Passed its thresholds and did not get worse than its baseline.
  bool ok() const { return passed && !baseline.worse(); }
};

// The figure `key`, NaN when the run has none.
double figure(const ScenarioResult& result, const std::string& key);

// Reads RUN_DIR/summary.json into a result named as runs.json will list it. Every number outside
// arrays becomes a figure under its dotted key ("max_joint_error_rad.overall", "bus.lost_frames"),
// and a list of numbers at the top level its largest entry under its key ("max_torque_ratio", as
// the threshold of that name takes it), except the scenario's settings (limits, render) and the
// lists that are not figures (thresholds, events, faults).
ScenarioResult read_scenario_result(const std::string& run_dir, const std::string& directory);

// A summary.json for a run that ended before writing its own (its worker crashed or was killed):
// passed false, end "error" and the message. Written atomically.
void write_error_summary(const std::string& run_dir, const std::string& scenario,
                         const std::string& message);

// runs.json: a list with one object per result, in the given order (docs/scale.md).
std::string runs_json(const std::vector<ScenarioResult>& results);
// Reads a runs.json that runs_json wrote. Throws SuiteError naming the file and the entry.
std::vector<ScenarioResult> read_runs_json(const std::string& path);

// junit.xml for the whole suite: one <testcase> per scenario, a <failure> naming every failed
// threshold with its value and limit and every figure worse than its baseline, an <error> for a
// run that stopped with an error.
std::string suite_junit_xml(const std::string& suite_name,
                            const std::vector<ScenarioResult>& results);

}  // namespace mrtsltp::report
