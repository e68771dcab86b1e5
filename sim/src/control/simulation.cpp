#include "mrtsltp/sim/control/simulation.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "bench.hpp"
#include "end_detector.hpp"
#include "fault_injector.hpp"
#include "mrtsltp/sim/control/controller.hpp"
#include "mrtsltp/sim/plant/robot.hpp"
#include "mrtsltp/sim/scenario/bundled_model.hpp"
#include "recorder.hpp"

namespace mrtsltp::sim {

const char* run_end_name(RunEnd end) {
  switch (end) {
    case RunEnd::Finished: return "finished";
    case RunEnd::Stopped: return "stopped";
    case RunEnd::Fault: return "fault";
    case RunEnd::Timeout: return "timeout";
    case RunEnd::Error: return "error";
  }
  return "";
}

void check_model(const Scenario& scenario) {
  OffscreenSize buffer;
  try {
    // Loading with the scenario's plant checks every joint, rotor, motor actuator and reducer.
    const Robot robot(scenario.model_file, scenario.plant, 1);
    buffer = {robot.model()->vis.global.offwidth, robot.model()->vis.global.offheight};
  } catch (const ModelError& e) {
    throw ScenarioError(scenario.model_origin + ": " + e.what());
  }
  check_offscreen_buffer(scenario, buffer);
}

namespace {

// A figure of a run that recorded no cycle (docs/run-output.md).
constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// The calling thread's CPU time: on a machine shared with other work the loop's own cost, which
// its wall time is not.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The run itself, filling `record` cycle by cycle; throws where the run cannot go on.
void run_cycles(const Scenario& scenario, const planner::Waypoints& input, RunRecord& record) {
  const double period = scenario.planner.options.period;
  // Task scheduling (section 5.1): the communication task every cycle, the planning task every
  // planning_cycles of them unless a stall holds it.
  const std::size_t planning_cycles = sim::planning_cycles(scenario);
  // A plant the physics cannot integrate even braked at its start throws PhysicsDiverged here:
  // the run ends as an error (simulate), with the message and no cycle recorded.
  Bench bench(scenario, input.positions.front());
  Controller controller(scenario.limits, scenario.planner, input, scenario.events);
  FaultInjector faults(scenario.faults, period);
  record.round_trip_cycles =
      static_cast<int>(scenario.bus.output_delay_cycles + scenario.bus.input_delay_cycles);
  const std::size_t max_cycles = run_cycles(scenario);
  Recorder recorder(record, max_cycles, bench);
  EndDetector end;

  Eigen::VectorXd preset(Bench::kAxes), previous_preset = input.positions.front();
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_s();
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * period;
    if (k == max_cycles) {
      // The end was not reached: the run lasted at least until its last cycle.
      record.end = RunEnd::Timeout;
      record.duration_s = record.t.empty() ? kNotMeasured : record.t.back();
      break;
    }
    faults.inject_due(t, bench);
    if (!end.faulted()) {  // after a fault the controller sends no new presets
      if (k % planning_cycles == 0 && faults.planner_runs(t)) controller.planning_task(t);
      if (!controller.communication_task(preset)) recorder.underrun(t);
    }
    if (!bench.exchange(preset, previous_preset, period)) ++record.lost_frames;
    previous_preset = preset;
    recorder.sample_sync(bench);
    try {
      bench.step_physics();
    } catch (const PhysicsDiverged&) {
      // Nothing after this is physics (MuJoCo has reset the state): the record ends with this
      // cycle's row, taken at its SYNC0 before the step, and a fault.
      recorder.diverged(t);
      recorder.finish_row(t, preset, bench);
      if (!end.faulted()) record.planned_cycles = record.t.size();
      record.end = RunEnd::Fault;
      record.duration_s = t;
      break;
    }
    // At rest, and (unless a fault's quick stop took over) executing the controller's latest
    // preset: with a long output delay the drives are still on older ones when the controller is
    // done, and the robot may not even have started.
    const bool at_rest = recorder.finish_row(t, preset, bench) &&
                         (end.faulted() || recorder.executes(preset, bench));
    if (!end.faulted()) record.planned_cycles = record.t.size();
    if (!end.faulted() && !record.faults.empty()) {
      // A fault anywhere ends the motion in a controlled stop: every drive brakes on its quick
      // stop ramp.
      end.fault_at(t);
      bench.master().quick_stop();
    }
    if (const std::optional<RunEnd> ended =
            end.check(t, at_rest, controller.done(), controller.planner().stop_requested())) {
      record.end = *ended;
      record.ended_at_rest = at_rest;
      record.duration_s = t - (EndDetector::kRestCycles - 1) * period;
      break;
    }
  }
  record.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  record.cpu_s = thread_cpu_s() - cpu_start;
  record.events = controller.commands().responses();
  record.replans = controller.planner().replan_stats();
}

}  // namespace

RunRecord simulate(const Scenario& scenario, const planner::Waypoints& input) {
  RunRecord record;
  const auto wall_start = std::chrono::steady_clock::now();
  try {
    run_cycles(scenario, input, record);
  } catch (const std::exception& e) {
    Recorder::keep_whole_cycles(record);
    record.end = RunEnd::Error;
    record.error = e.what();
    record.error_is_defect = dynamic_cast<const std::runtime_error*>(&e) == nullptr;
    record.duration_s = record.t.empty() ? kNotMeasured : record.t.back();
    record.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }
  return record;
}

}  // namespace mrtsltp::sim
