// One scenario run end to end: the controller (section 5) feeds the emulated EtherCAT drives every
// 1 ms; the drives servo the joints of the MuJoCo robot; the physics steps one control cycle. The
// recorder keeps, per cycle, the preset and the actual positions in the drives' own time frame
// (docs/run-output.md), so their difference is the servo's tracking error.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mrtsltp/io/command_schedule.hpp"
#include "mrtsltp/planner/duration_stats.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

struct FaultRecord {
  double time_s = 0;
  int axis = -1;           // 0-based; -1 for the controller's own (buffer underrun)
  std::uint16_t code = 0;  // CiA 402 / CiA 301 error code
  FaultKind kind = FaultKind::DriveFault;
};

// How a run ended.
enum class RunEnd {
  Finished,  // the whole path done, at rest at its end
  Stopped,   // at rest after a stop command that no resume followed
  Fault,     // a fault, then a controlled stop
  Timeout,   // not ended by the scenario's max_sim_time_s
  Error,     // the run could not go on (the bus or drives did not come up, the physics diverged)
};
// "finished", "stopped", "fault", "timeout", "error": the one spelling in summary.json and the
// report.
const char* run_end_name(RunEnd end);

struct RunRecord {
  std::vector<double> t;  // s, one per control cycle from 0
  // The controller's preset sent in the cycle (planned, S-filtered), rad. After a fault the
  // controller sends no more: rows from planned_cycles on repeat its last preset.
  std::vector<robot::Vector6d> preset;
  // The set-point each drive applied at t (on the quick stop ramp after a fault), rad (counts).
  std::vector<robot::Vector6d> command;
  std::vector<robot::Vector6d> actual;  // the drive's position actual value at t, rad (counts)
  // The joints' load-side (link) positions at t, rad, unquantised: the arm after its reducers,
  // what a laser tracker at the tool sees through forward kinematics (on the paper's bench, the
  // motors: there is no load).
  std::vector<robot::Vector6d> load;
  // The total motor torque of each axis in the cycle's last servo step (the drive's saturated
  // demand, which its limit bounds), Nm at the joint, and each drive's torque limit (0x6072):
  // NaN until the drives are read, so that a run that ended while starting does not report 0.
  std::vector<robot::Vector6d> torque;
  robot::Vector6d torque_limit =
      robot::Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  // The rows whose preset came from the planner: all of them, or those before the first fault.
  std::size_t planned_cycles = 0;
  bool ended_at_rest = false;  // every joint was at rest when the run ended
  // What each drive reports in its TxPDO in that cycle: statusword, following error (0x60F4,
  // rad) and error code.
  std::vector<std::array<std::uint16_t, 6>> statusword, error_code;
  std::vector<robot::Vector6d> following_error;
  std::vector<FaultRecord> faults;
  std::vector<io::CommandResponse> events;
  RunEnd end = RunEnd::Timeout;
  // Time at which the end was reached (at rest); NaN, not measured, when no cycle was recorded.
  double duration_s = std::numeric_limits<double>::quiet_NaN();
  double wall_s = 0;  // wall time of the cycle loop (no rendering)
  double cpu_s = 0;   // CPU time of the calling thread in the cycle loop (benchmarks)
  planner::DurationStats replans;
  int round_trip_cycles = 0;  // the bus's output + input delay
  std::uint64_t lost_frames = 0;
  // RunEnd::Error: what stopped the run; the rows above are the whole cycles before it.
  std::string error;
  bool error_is_defect = false;  // the error was not a std::runtime_error: a bug of ours
};

// Loads the scenario's model as a run does (the joints j1..j6, actuators act1..act6 as position
// servos, the site tcp) and checks that its offscreen buffer holds the scenario's frames when
// rendering is on. Throws ScenarioError at the scenario's `model` key if the model cannot be used,
// so that `check` and `run` refuse it before anything runs.
void check_model(const Scenario& scenario);

// Runs the scenario with the given planner input. Never throws for a failure once the run has
// started: the bus or the drives not coming up, the physics diverging (std::runtime_error) or a
// defect (any other exception) end the record with RunEnd::Error and the message, keeping every
// whole cycle recorded before it.
// MuJoCo's instability warning during the run is its fault (FaultKind::PhysicsDiverged, with its
// time): the record ends with the cycle it happened in, without a controlled stop.
RunRecord simulate(const Scenario& scenario, const planner::Waypoints& input);

}  // namespace mrtsltp::sim
