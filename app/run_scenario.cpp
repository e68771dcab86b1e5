#include "run_scenario.hpp"

#include <cmath>
#include <csignal>

#include "mrtsltp/report/files/run_output.hpp"
#include "mrtsltp/report/page/run_report.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/metrics/run_metrics.hpp"

namespace mrtsltp::app {

namespace {

// SIGINT, SIGTERM and SIGHUP held back while the record is written, so that a run interrupted
// then still ends with its whole record (a few milliseconds later) rather than part of it: the
// record is all of its files or none (docs/run-output.md, "Interrupted runs").
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, s);
    ::sigprocmask(SIG_BLOCK, &held, &before_);
  }
  ~SignalsHeld() { ::sigprocmask(SIG_SETMASK, &before_, nullptr); }  // a held one arrives now
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t before_;
};

// Six instants evenly over the run, or the scenario's own; none for a run that recorded no cycle
// (its duration not measured: NaN), which has nothing to show.
std::vector<double> frame_times(const sim::Scenario& scenario, double duration) {
  if (std::isnan(duration)) return {};
  if (!scenario.render.frame_times_s.empty()) return scenario.render.frame_times_s;
  std::vector<double> t;
  for (int i = 0; i < 6; ++i) t.push_back(duration * i / 5);
  return t;
}

}  // namespace

ScenarioRunStatus run_scenario(const sim::Scenario& scenario, const std::string& directory,
                               bool render) {
  const planner::Waypoints input = sim::joint_input(scenario);
  const sim::RunRecord record = sim::simulate(scenario, input);
  const sim::RunMetrics metrics = sim::evaluate(scenario, record);
  {
    const SignalsHeld held;
    report::write_run_output(
        directory, {scenario, input, record, metrics, frame_times(scenario, record.duration_s)});
  }
  ScenarioRunStatus status;
  status.passed = metrics.passed;
  if (record.end == sim::RunEnd::Error && record.error_is_defect) status.defect = record.error;
  // A report needs at least two cycles to plot; a run that stopped before has its record only.
  if (render && scenario.render.enabled && record.t.size() >= 2) {
    report::RunReportOptions options;
    options.frame_width = scenario.render.width;
    options.frame_height = scenario.render.height;
    try {
      report::render_run_report(directory, options);
    } catch (const std::runtime_error& e) {
      status.defect = std::string("report of ") + scenario.name + ": " + e.what();
    }
  }
  return status;
}

}  // namespace mrtsltp::app
