#include "recorder.hpp"

#include <algorithm>
#include <cmath>

#include "mrtsltp/sim/ethercat/counts.hpp"

namespace mrtsltp::sim {

namespace {

// After the path is done (or a stop or fault), the run goes on until the robot is at rest.
constexpr double kRestSpeed = 1e-4;  // rad/s on every joint

FaultKind drive_fault_kind(std::uint16_t code) {
  switch (code) {
    case ethercat::error_code::kFollowingError: return FaultKind::FollowingError;
    case ethercat::error_code::kWatchdog: return FaultKind::Watchdog;
    case ethercat::error_code::kCommunication: return FaultKind::Communication;
    default: return FaultKind::DriveFault;
  }
}

}  // namespace

Recorder::Recorder(RunRecord& record, std::size_t max_cycles, Bench& bench) : record_(record) {
  // Every column at once, so that appending a row copies nothing (up to 100 s of cycles).
  const std::size_t rows = std::min<std::size_t>(max_cycles, 100000);
  record_.t.reserve(rows);
  for (auto* v : {&record_.preset, &record_.command, &record_.actual, &record_.load,
                  &record_.torque, &record_.following_error})
    v->reserve(rows);
  record_.statusword.reserve(rows);
  record_.error_code.reserve(rows);
  for (int i = 0; i < Bench::kAxes; ++i)
    record_.torque_limit(i) = bench.master().drive(i).parameters().max_torque_nm;
}

void Recorder::sample_sync(Bench& bench) {
  // The load side: the link joints after the reducers (on the paper's bench, the motors).
  load_ = bench.robot().joint_positions();
  for (int i = 0; i < Bench::kAxes; ++i) {
    const double per_rad = bench.counts_per_rad(i);
    const MujocoAxis& axis = bench.axis(i);
    command_(i) = ethercat::counts_to_rad(ethercat::to_counts(axis.set_point(), per_rad), per_rad);
    actual_(i) = ethercat::counts_to_rad(ethercat::to_counts(axis.position(), per_rad), per_rad);
  }
}

bool Recorder::executes(const Eigen::VectorXd& preset, const Bench& bench) const {
  for (int i = 0; i < Bench::kAxes; ++i) {
    if (std::abs(command_(i) - preset(i)) * bench.counts_per_rad(i) > 1.0) return false;
  }
  return true;
}

bool Recorder::finish_row(double t, const Eigen::VectorXd& preset, Bench& bench) {
  using ethercat::State;
  std::array<std::uint16_t, Bench::kAxes> statusword{}, error_code{};
  robot::Vector6d following_error, torque;
  bool at_rest = true;
  for (int i = 0; i < Bench::kAxes; ++i) {
    const ethercat::Drive& drive = bench.master().drive(i);
    const MujocoAxis& axis = bench.axis(i);
    statusword[i] = drive.status().statusword;
    error_code[i] = drive.status().error_code;
    following_error(i) = drive.status().following_error / bench.counts_per_rad(i);
    torque(i) = axis.torque();
    // The drives' side: a link still ringing on its reducer at a few micrometres is the settling
    // metrics' (the load side), not a reason to run on.
    at_rest = at_rest && std::abs(axis.velocity()) < kRestSpeed;
    const State state = drive.state();
    if (state != State::kFault && state != State::kFaultReactionActive) continue;
    bool known = false;  // each drive's first fault is recorded
    for (const FaultRecord& r : record_.faults) known = known || r.axis == i;
    const std::uint16_t code = drive.status().error_code;
    if (!known) record_.faults.push_back({t, i, code, drive_fault_kind(code)});
  }
  record_.t.push_back(t);
  record_.preset.push_back(robot::Vector6d(preset));
  record_.command.push_back(command_);
  record_.actual.push_back(actual_);
  record_.load.push_back(load_);
  record_.torque.push_back(torque);
  record_.statusword.push_back(statusword);
  record_.error_code.push_back(error_code);
  record_.following_error.push_back(following_error);
  return at_rest;
}

void Recorder::keep_whole_cycles(RunRecord& record) {
  const std::size_t whole =
      std::min({record.t.size(), record.preset.size(), record.command.size(), record.actual.size(),
                record.load.size(), record.torque.size(), record.statusword.size(),
                record.error_code.size(), record.following_error.size()});
  record.t.resize(whole);
  record.preset.resize(whole);
  record.command.resize(whole);
  record.actual.resize(whole);
  record.load.resize(whole);
  record.torque.resize(whole);
  record.statusword.resize(whole);
  record.error_code.resize(whole);
  record.following_error.resize(whole);
  record.planned_cycles = std::min(record.planned_cycles, whole);
}

}  // namespace mrtsltp::sim
