// The EtherCAT state machine of a slave (ETG.1000.6 section 6.4; see esm.hpp).
#include <cstdint>

#include "mrtsltp/sim/ethercat/esm.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

bool known(std::uint8_t s) { return s == 0x01 || s == 0x02 || s == 0x03 || s == 0x04 || s == 0x08; }

// The next state up from `s` (Init -> Pre-Op -> Safe-Op -> Op): the only upward steps allowed.
AlState step_up(AlState s) {
  switch (s) {
    case AlState::kInit: return AlState::kPreOp;
    case AlState::kPreOp: return AlState::kSafeOp;
    default: return AlState::kOp;
  }
}

}  // namespace

void Esm::write_control(std::uint8_t al_control) {
  const bool acknowledge = (al_control & kAlErrorBit) != 0;
  const std::uint8_t requested = al_control & 0x0F;
  if (status_.error) {
    if (!acknowledge) return;  // an unacknowledged error blocks every request
    status_.error = false;
    status_.code = al_status_code::kNoError;
  }
  if (!known(requested)) return refuse(al_status_code::kUnknownState);
  const AlState target = static_cast<AlState>(requested);
  if (target == AlState::kBoot) return refuse(al_status_code::kBootstrapNotSupported);
  if (target == state()) return;
  if (static_cast<std::uint8_t>(target) < static_cast<std::uint8_t>(state())) return enter(target);
  if (target != step_up(state())) return refuse(al_status_code::kInvalidStateChange);
  if (target == AlState::kOp && !outputs_received_) return refuse(al_status_code::kNoValidOutputs);
  enter(target);
}

void Esm::frame_received() {
  if (state() == AlState::kSafeOp) outputs_received_ = true;
}

void Esm::watchdog_expired() {
  if (state() != AlState::kOp) return;
  enter(AlState::kSafeOp);
  refuse(al_status_code::kSyncManagerWatchdog);
}

std::uint8_t Esm::working_counter() const {
  return static_cast<std::uint8_t>((inputs_valid() ? 1 : 0) + (outputs_valid() ? 2 : 0));
}

void Esm::enter(AlState s) {
  status_.state = s;
  outputs_received_ = false;  // Safe-Op -> Op needs outputs seen in this stay in Safe-Op
}

void Esm::refuse(std::uint16_t code) {
  status_.error = true;
  status_.code = code;
}

}  // namespace mrtsltp::sim::ethercat
