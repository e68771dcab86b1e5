// The CiA 402 state machine as tables (IEC 61800-7-201, PDS state machine; see cia402.hpp).
#include <cstdint>
#include <optional>

#include "mrtsltp/sim/ethercat/cia402.hpp"

namespace mrtsltp::sim::ethercat {

Command decode_controlword(std::uint16_t cw, std::uint16_t previous) {
  namespace c = controlword;
  // Fault reset is the 0->1 edge of bit 7, whatever the other bits say. While bit 7 stays high the
  // command table has no entry (all other commands need bit 7 = 0): no command.
  if (cw & c::kFaultResetBit) {
    return (previous & c::kFaultResetBit) ? Command::kNone : Command::kFaultReset;
  }
  // Priority as in the command coding table: Disable voltage (bit 1 = 0) overrides Quick stop
  // (bit 2 = 0), which overrides the rest.
  if (!(cw & c::kEnableVoltageBit)) return Command::kDisableVoltage;
  if (!(cw & c::kQuickStopBit)) return Command::kQuickStop;
  if (!(cw & c::kSwitchOnBit)) return Command::kShutdown;
  return (cw & c::kEnableOperationBit) ? Command::kEnableOperation : Command::kSwitchOn;
}

Transition apply_command(State s, Command c, QuickStopOption option) {
  const Transition stay{s, -1};
  switch (s) {
    case State::kNotReadyToSwitchOn:
    case State::kFaultReactionActive: return stay;  // both leave only by internal events (1, 14)
    case State::kSwitchOnDisabled:
      return c == Command::kShutdown ? Transition{State::kReadyToSwitchOn, 2} : stay;
    case State::kReadyToSwitchOn:
      switch (c) {
        case Command::kSwitchOn: return {State::kSwitchedOn, 3};
        // "Switch on + enable operation": 3, then 4 automatically within the same cycle.
        case Command::kEnableOperation: return {State::kOperationEnabled, 4};
        case Command::kDisableVoltage:
        case Command::kQuickStop: return {State::kSwitchOnDisabled, 7};
        default: return stay;
      }
    case State::kSwitchedOn:
      switch (c) {
        case Command::kEnableOperation: return {State::kOperationEnabled, 4};
        case Command::kShutdown: return {State::kReadyToSwitchOn, 6};
        case Command::kDisableVoltage:
        case Command::kQuickStop: return {State::kSwitchOnDisabled, 10};
        default: return stay;
      }
    case State::kOperationEnabled:
      switch (c) {
        case Command::kSwitchOn: return {State::kSwitchedOn, 5};  // "Disable operation"
        case Command::kShutdown: return {State::kReadyToSwitchOn, 8};
        case Command::kDisableVoltage: return {State::kSwitchOnDisabled, 9};
        case Command::kQuickStop: return {State::kQuickStopActive, 11};
        default: return stay;
      }
    case State::kQuickStopActive:
      if (c == Command::kDisableVoltage) return {State::kSwitchOnDisabled, 12};
      // 16 exists only for option codes 5-8 (stay in Quick stop active).
      if (c == Command::kEnableOperation && option == QuickStopOption::kRampAndStay) {
        return {State::kOperationEnabled, 16};
      }
      return stay;
    case State::kFault:
      return c == Command::kFaultReset ? Transition{State::kSwitchOnDisabled, 15} : stay;
  }
  return stay;
}

std::uint16_t state_bits(State s) {
  namespace b = statusword;
  switch (s) {
    case State::kNotReadyToSwitchOn: return 0;                   // x0xx 0000
    case State::kSwitchOnDisabled: return b::kSwitchOnDisabled;  // x1xx 0000
    case State::kReadyToSwitchOn:                                // x01x 0001
      return b::kQuickStop | b::kVoltageEnabled | b::kReadyToSwitchOn;
    case State::kSwitchedOn:  // x01x 0011
      return b::kQuickStop | b::kVoltageEnabled | b::kReadyToSwitchOn | b::kSwitchedOn;
    case State::kOperationEnabled:  // x01x 0111
      return b::kQuickStop | b::kVoltageEnabled | b::kReadyToSwitchOn | b::kSwitchedOn |
             b::kOperationEnabled;
    case State::kQuickStopActive:  // x00x 0111
      return b::kVoltageEnabled | b::kReadyToSwitchOn | b::kSwitchedOn | b::kOperationEnabled;
    case State::kFaultReactionActive:  // x0xx 1111
      return b::kReadyToSwitchOn | b::kSwitchedOn | b::kOperationEnabled | b::kFault;
    case State::kFault: return b::kFault;  // x0xx 1000
  }
  return 0;
}

std::optional<State> decode_state(std::uint16_t sw) {
  // The standard's masks: 0x4F for the states where bit 5 is "x", 0x6F where it matters.
  switch (sw & 0x4F) {
    case 0x00: return State::kNotReadyToSwitchOn;
    case 0x40: return State::kSwitchOnDisabled;
    case 0x0F: return State::kFaultReactionActive;
    case 0x08: return State::kFault;
    default: break;
  }
  switch (sw & 0x6F) {
    case 0x21: return State::kReadyToSwitchOn;
    case 0x23: return State::kSwitchedOn;
    case 0x27: return State::kOperationEnabled;
    case 0x07: return State::kQuickStopActive;
    default: return std::nullopt;
  }
}

const char* to_string(State s) {
  switch (s) {
    case State::kNotReadyToSwitchOn: return "Not ready to switch on";
    case State::kSwitchOnDisabled: return "Switch on disabled";
    case State::kReadyToSwitchOn: return "Ready to switch on";
    case State::kSwitchedOn: return "Switched on";
    case State::kOperationEnabled: return "Operation enabled";
    case State::kQuickStopActive: return "Quick stop active";
    case State::kFaultReactionActive: return "Fault reaction active";
    case State::kFault: return "Fault";
  }
  return "?";
}

}  // namespace mrtsltp::sim::ethercat
