// The bus master: ESM start-up, the CiA 402 enable automaton and the 1 ms process data exchange
// (see master.hpp).
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "mrtsltp/sim/ethercat/cia402.hpp"
#include "mrtsltp/sim/ethercat/master.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

bool below(AlState a, AlState b) {
  return static_cast<std::uint8_t>(a) < static_cast<std::uint8_t>(b);
}

AlState step_towards(AlState from, AlState to) {
  if (below(to, from)) return to;  // down: any lower state directly
  switch (from) {                  // up: one step at a time
    case AlState::kInit: return AlState::kPreOp;
    case AlState::kPreOp: return AlState::kSafeOp;
    default: return AlState::kOp;
  }
}

bool follows_target(const TxPdo& input) {
  return decode_state(input.statusword) == State::kOperationEnabled &&
         (input.statusword & statusword::kCspFollowsTarget) != 0;
}

}  // namespace

Master::Master(const BusParameters& parameters, std::vector<Drive> drives)
    : drives_(std::move(drives)), slaves_(drives_.size()), link_(parameters, drives_.size()) {
  if (drives_.empty()) throw std::invalid_argument("ethercat: a bus needs at least one drive");
  for (std::size_t i = 0; i < drives_.size(); ++i) slaves_[i].al = drives_[i].al_status();
}

void Master::request_state(AlState state) {
  requested_state_ = state;
  for (Slave& s : slaves_) s.acknowledge = s.al.error;
}

void Master::enable() { request_ = Request::kEnable; }
void Master::disable() { request_ = Request::kDisable; }
void Master::quick_stop() { request_ = Request::kQuickStop; }

void Master::reset_faults() {
  for (Slave& s : slaves_) {
    s.reset_fault = s.input_valid && decode_state(s.input.statusword) == State::kFault;
  }
}

void Master::set_target(std::size_t axis, std::int32_t position_counts,
                        std::int32_t velocity_offset_counts_s,
                        std::int16_t torque_offset_permille) {
  RxPdo& p = slaves_[axis].set_point;
  p.target_position = position_counts;
  p.velocity_offset = velocity_offset_counts_s;
  p.torque_offset = torque_offset_permille;
}

CycleReport Master::cycle() {
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    step_esm(i);
    build_output(i);
  }
  Frame& sent = link_.send(cycle_);
  for (std::size_t i = 0; i < drives_.size(); ++i) sent.outputs[i] = encode(slaves_[i].output);

  // The drives' SYNC0: each takes the newest frame that reached it and writes its inputs into it.
  Frame* arrived = link_.arrive(cycle_);
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    Drive& d = drives_[i];
    d.cycle(arrived != nullptr ? &arrived->outputs[i] : nullptr);
    if (arrived == nullptr) continue;
    const std::uint8_t wkc = d.working_counter();
    arrived->slave_working_counter[i] = wkc;
    if (wkc != 0) arrived->inputs[i] = d.inputs();
    arrived->working_counter = static_cast<std::uint16_t>(arrived->working_counter + wkc);
  }

  CycleReport report;
  report.cycle = cycle_;
  report.expected_working_counter = static_cast<std::uint16_t>(3 * drives_.size());
  if (const Frame* back = link_.receive(cycle_)) {
    report.frame_received = true;
    report.frame_sent_cycle = back->sent_cycle;
    report.working_counter = back->working_counter;
    for (std::size_t i = 0; i < drives_.size(); ++i) {
      Slave& s = slaves_[i];
      const std::uint8_t wkc = back->slave_working_counter[i];
      if (wkc == 0) continue;  // the slave did not supply inputs (below Safe-Op)
      s.input = decode(back->inputs[i]);
      s.input_valid = true;
      if (wkc == 1) s.safe_op_seen = true;  // it passed the slave in Safe-Op: outputs seen
    }
  }
  for (std::size_t i = 0; i < drives_.size(); ++i) slaves_[i].al = drives_[i].al_status();
  ++cycle_;
  return report;
}

bool Master::operational() const {
  for (const Slave& s : slaves_) {
    if (s.al.state != AlState::kOp || s.al.error) return false;
  }
  return true;
}

bool Master::enabled() const {
  for (const Slave& s : slaves_) {
    if (!s.input_valid || !follows_target(s.input)) return false;
  }
  return true;
}

void Master::step_esm(std::size_t i) {
  Slave& s = slaves_[i];
  Drive& d = drives_[i];
  s.al = d.al_status();
  if (s.al.error) {
    if (!s.acknowledge) return;  // stopped until request_state() acknowledges
    d.write_al_control(static_cast<std::uint8_t>(
        static_cast<std::uint8_t>(step_towards(s.al.state, requested_state_)) | kAlErrorBit));
    s.acknowledge = false;
  } else if (s.al.state != requested_state_) {
    const AlState next = step_towards(s.al.state, requested_state_);
    // Safe-Op -> Op only once the slave has had outputs, or it would refuse (0x0019).
    if (next == AlState::kOp && !s.safe_op_seen) return;
    d.write_al_control(static_cast<std::uint8_t>(next));
  }
  s.al = d.al_status();
  if (s.al.state != AlState::kSafeOp) s.safe_op_seen = false;
}

void Master::build_output(std::size_t i) {
  Slave& s = slaves_[i];
  // A fault reset is one rising edge: done once the drive is seen out of Fault.
  if (s.reset_fault && decode_state(s.input.statusword) != State::kFault) s.reset_fault = false;
  RxPdo& out = s.output;
  out.modes_of_operation = kModeCyclicSynchronousPosition;
  out.controlword = controlword_for(i);
  if (s.input_valid && follows_target(s.input)) {
    out.target_position = s.set_point.target_position;
    out.velocity_offset = s.set_point.velocity_offset;
    out.torque_offset = s.set_point.torque_offset;
    return;
  }
  // Not following yet: send the position actual value, and make it the controller's target too,
  // so that the hand-over to the controller starts where the axis is.
  out.target_position = s.input.position_actual;
  out.velocity_offset = 0;
  out.torque_offset = 0;
  s.set_point = out;
}

std::uint16_t Master::controlword_for(std::size_t i) const {
  namespace cw = controlword;
  const Slave& s = slaves_[i];
  if (!s.input_valid) return cw::kDisableVoltage;
  const std::optional<State> state = decode_state(s.input.statusword);
  if (!state) return cw::kDisableVoltage;
  if (*state == State::kFault) return s.reset_fault ? cw::kFaultReset : cw::kDisableVoltage;
  switch (request_) {
    case Request::kDisable: return cw::kDisableVoltage;
    case Request::kQuickStop: return cw::kQuickStop;
    case Request::kEnable: break;
  }
  switch (*state) {
    case State::kSwitchOnDisabled: return cw::kShutdown;
    case State::kReadyToSwitchOn: return cw::kSwitchOn;
    case State::kSwitchedOn:
    case State::kOperationEnabled:
    case State::kQuickStopActive: return cw::kEnableOperation;
    default: return cw::kDisableVoltage;
  }
}

}  // namespace mrtsltp::sim::ethercat
