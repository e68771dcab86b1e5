#include "mrtsltp/sim/control/simulation.hpp"

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "mrtsltp/sim/control/controller.hpp"
#include "mrtsltp/sim/ethercat/counts.hpp"
#include "mrtsltp/sim/ethercat/master.hpp"
#include "mrtsltp/sim/plant/mujoco_axis.hpp"
#include "mrtsltp/sim/plant/robot.hpp"

namespace mrtsltp::sim {

namespace {

using ethercat::State;

constexpr int kAxes = Robot::kJoints;
constexpr int kStartupCycleLimit = 500;
constexpr int kSubsteps = 1;
// After the path is done (or a stop or fault), the run goes on until the robot is at rest.
constexpr double kRestSpeed = 1e-4;     // rad/s on every joint
constexpr int kRestCycles = 20;         // consecutive cycles at rest that end the run
constexpr double kFaultSettleS = 2.0;   // a fault's controlled stop is given this long

FaultKind drive_fault_kind(std::uint16_t code) {
  switch (code) {
    case ethercat::error_code::kFollowingError: return FaultKind::FollowingError;
    case ethercat::error_code::kWatchdog: return FaultKind::Watchdog;
    case ethercat::error_code::kCommunication: return FaultKind::Communication;
    default: return FaultKind::DriveFault;
  }
}

struct Bench {
  Robot robot;
  std::vector<MujocoAxis> axes;
  std::unique_ptr<ethercat::Master> master;
  double counts_per_rad = 0;
};

// Brings the bus to Op and the drives to Operation enabled, holding the start position.
void start_up(Bench& b, const Eigen::VectorXd& start) {
  auto hold = [&] {
    for (int i = 0; i < kAxes; ++i) {
      b.master->set_target(i, ethercat::rad_to_bus_counts(start[i], b.counts_per_rad));
    }
    b.master->cycle();
    b.robot.step();
  };
  b.master->request_state(ethercat::AlState::kOp);
  for (int c = 0; !b.master->operational(); ++c) {
    if (c == kStartupCycleLimit) throw std::runtime_error("the EtherCAT slaves did not reach Op");
    hold();
  }
  b.master->enable();
  for (int c = 0; !b.master->enabled(); ++c) {
    if (c == kStartupCycleLimit) throw std::runtime_error("the drives did not reach Operation enabled");
    hold();
  }
}

}  // namespace

const char* run_end_name(RunEnd end) {
  switch (end) {
    case RunEnd::Finished: return "finished";
    case RunEnd::Stopped: return "stopped";
    case RunEnd::Fault: return "fault";
    case RunEnd::Timeout: return "timeout";
  }
  return "";
}

RunRecord simulate(const Scenario& scenario, const planner::Waypoints& input) {
  const double period = scenario.planner.options.period;
  const int planning_cycles = static_cast<int>(std::lround(scenario.planner.planning_period_s / period));
  Bench b{Robot(scenario.model_file, kSubsteps), {}, nullptr};
  // The robot stands at the path's start, held there by its brakes until the drives are enabled
  // (MujocoAxis::disable), so the drives latch exactly the start position.
  b.robot.set_joint_positions(robot::Vector6d(input.positions.front()));
  b.robot.set_ctrl(robot::Vector6d(input.positions.front()));
  b.axes.reserve(kAxes);  // the drives keep references: no reallocation
  std::vector<ethercat::Drive> drives;
  for (int i = 0; i < kAxes; ++i) {
    b.axes.emplace_back(b.robot, i);
    drives.emplace_back(scenario.drive, b.axes.back());
  }
  b.counts_per_rad = drives.front().counts_per_rad();
  b.master = std::make_unique<ethercat::Master>(scenario.bus, std::move(drives));
  start_up(b, input.positions.front());

  Controller controller(scenario.limits, scenario.planner, input, scenario.events);
  RunRecord record;
  record.round_trip_cycles = static_cast<int>(scenario.bus.output_delay_cycles + scenario.bus.input_delay_cycles);
  const std::size_t max_cycles = static_cast<std::size_t>(scenario.max_sim_time_s / period);
  for (auto* v : {&record.preset, &record.command, &record.actual}) v->reserve(std::min<std::size_t>(max_cycles, 100000));

  Eigen::VectorXd preset(kAxes), previous_preset = input.positions.front();
  std::vector<bool> injected(scenario.faults.size(), false);
  double planner_stalled_until = -1;
  bool faulted = false;
  double fault_time = 0;
  int rest_cycles = 0;
  const auto wall_start = std::chrono::steady_clock::now();
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * period;
    if (k == max_cycles) {
      record.end = RunEnd::Timeout;
      break;
    }
    for (std::size_t f = 0; f < scenario.faults.size(); ++f) {
      const FaultInjection& fault = scenario.faults[f];
      if (injected[f] || fault.time_s > t + 0.5 * period) continue;
      injected[f] = true;
      if (fault.kind == FaultInjection::Kind::BlockJoint) b.axes[fault.axis].block();
      if (fault.kind == FaultInjection::Kind::LoseFrames) {
        b.master->lose_frames(static_cast<std::uint64_t>(std::lround(fault.duration_s / period)));
      }
      if (fault.kind == FaultInjection::Kind::StallPlanner) planner_stalled_until = fault.time_s + fault.duration_s;
    }
    if (!faulted) {
      const bool planner_runs = t >= planner_stalled_until - 0.5 * period;
      if (k % static_cast<std::size_t>(planning_cycles) == 0 && planner_runs) controller.planning_task(t);
      if (!controller.communication_task(preset)) {
        record.faults.push_back({t, -1, 0, FaultKind::Underrun});
      }
    }
    // Buffer 4 -> RxPDO: target in counts, velocity offset from the preset's slope.
    for (int i = 0; i < kAxes; ++i) {
      const double velocity = (preset[i] - previous_preset[i]) / period;
      b.master->set_target(i, ethercat::rad_to_bus_counts(preset[i], b.counts_per_rad),
                           static_cast<std::int32_t>(std::lround(velocity * b.counts_per_rad)));
    }
    previous_preset = preset;
    const ethercat::CycleReport report = b.master->cycle();
    if (!report.frame_received) ++record.lost_frames;
    // Record in the drives' own time (CiA 402's following error 0x60F4 compares the two at the same
    // instant): the set-point the drive applied at this cycle's SYNC0 and the position the encoder
    // reads at that SYNC0, both in counts; then the physics runs the cycle.
    robot::Vector6d command, actual;
    bool at_rest = true;
    for (int i = 0; i < kAxes; ++i) {
      const MujocoAxis& axis = b.axes[i];
      command(i) = ethercat::counts_to_rad(ethercat::to_counts(axis.set_point(), b.counts_per_rad), b.counts_per_rad);
      actual(i) = ethercat::counts_to_rad(ethercat::to_counts(axis.position(), b.counts_per_rad), b.counts_per_rad);
    }
    b.robot.step();
    std::array<std::uint16_t, kAxes> statusword{}, error_code{};
    robot::Vector6d following_error;
    for (int i = 0; i < kAxes; ++i) {
      const ethercat::Drive& drive = b.master->drive(i);
      const MujocoAxis& axis = b.axes[i];
      statusword[i] = drive.status().statusword;
      error_code[i] = drive.status().error_code;
      following_error(i) = drive.status().following_error / b.counts_per_rad;
      at_rest = at_rest && std::abs(axis.velocity()) < kRestSpeed;
      const State state = drive.state();
      if (state != State::kFault && state != State::kFaultReactionActive) continue;
      bool known = false;  // each drive's first fault is recorded
      for (const FaultRecord& r : record.faults) known = known || r.axis == i;
      const std::uint16_t code = drive.status().error_code;
      if (!known) record.faults.push_back({t, i, code, drive_fault_kind(code)});
    }
    record.t.push_back(t);
    record.preset.push_back(robot::Vector6d(preset));
    record.command.push_back(command);
    record.actual.push_back(actual);
    record.statusword.push_back(statusword);
    record.error_code.push_back(error_code);
    record.following_error.push_back(following_error);

    if (!faulted && !record.faults.empty()) {
      // A fault anywhere ends the motion in a controlled stop: every drive brakes on its quick
      // stop ramp and the controller stops sending new presets.
      faulted = true;
      fault_time = t;
      b.master->quick_stop();
    }
    const bool settling = faulted || controller.done();
    rest_cycles = settling && at_rest ? rest_cycles + 1 : 0;
    if (rest_cycles >= kRestCycles || (faulted && t - fault_time > kFaultSettleS)) {
      record.end = faulted ? RunEnd::Fault
                   : controller.planner().stop_requested() ? RunEnd::Stopped
                                                           : RunEnd::Finished;
      record.duration_s = t - (kRestCycles - 1) * period;
      break;
    }
  }
  record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  record.events = controller.commands().responses();
  record.replans = controller.planner().replan_stats();
  return record;
}

}  // namespace mrtsltp::sim
