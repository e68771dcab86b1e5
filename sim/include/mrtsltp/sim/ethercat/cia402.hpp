// The CiA 402 drive state machine (IEC 61800-7-201, "PDS states"; CiA 402-2 section 6) as pure
// functions: controlword -> command, (state, command) -> next state with the transition number
// of the standard's table, state -> statusword bits 0-6, and back. The drive (drive.hpp) adds the
// internal events (13 fault, 14 fault reaction done, 12 quick stop done, 1 initialised).
//
// The transitions (numbers as in the standard's table):
//    0  Start                  -> Not ready to switch on   power on
//    1  Not ready to switch on -> Switch on disabled       initialisation done (automatic)
//    2  Switch on disabled     -> Ready to switch on       Shutdown
//    3  Ready to switch on     -> Switched on              Switch on
//    4  Switched on            -> Operation enabled        Enable operation
//    5  Operation enabled      -> Switched on              Disable operation
//    6  Switched on            -> Ready to switch on       Shutdown
//    7  Ready to switch on     -> Switch on disabled       Disable voltage or Quick stop
//    8  Operation enabled      -> Ready to switch on       Shutdown
//    9  Operation enabled      -> Switch on disabled       Disable voltage
//   10  Switched on            -> Switch on disabled       Disable voltage or Quick stop
//   11  Operation enabled      -> Quick stop active        Quick stop
//   12  Quick stop active      -> Switch on disabled       Disable voltage, or quick stop done
//                                                          with option code 1-4
//   13  any state              -> Fault reaction active    fault detected
//   14  Fault reaction active  -> Fault                    fault reaction done (automatic)
//   15  Fault                  -> Switch on disabled       Fault reset (rising edge of bit 7)
//   16  Quick stop active      -> Operation enabled        Enable operation, option code 5-8
#pragma once

#include <cstdint>
#include <optional>

#include "mrtsltp/sim/ethercat/parameters.hpp"

namespace mrtsltp::sim::ethercat {

enum class State : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};
inline constexpr int kStateCount = 8;

// Device control commands, decoded from controlword bits 0-3 and 7.
enum class Command : std::uint8_t {
  kNone,             // no command: bit 7 held high after a fault reset edge
  kShutdown,         // 0xxx x110   transitions 2, 6, 8
  kSwitchOn,         // 0xxx 0111   transition 3; also "Disable operation", transition 5
  kEnableOperation,  // 0xxx 1111   transitions 4, 16; from Ready to switch on 3 then 4
  kDisableVoltage,   // 0xxx xx0x   transitions 7, 9, 10, 12
  kQuickStop,        // 0xxx x01x   transitions 7, 10, 11
  kFaultReset,       // bit 7 0->1  transition 15
};
inline constexpr int kCommandCount = 7;

namespace controlword {
inline constexpr std::uint16_t kSwitchOnBit = 1u << 0;
inline constexpr std::uint16_t kEnableVoltageBit = 1u << 1;
inline constexpr std::uint16_t kQuickStopBit = 1u << 2;  // active low: 0 requests a quick stop
inline constexpr std::uint16_t kEnableOperationBit = 1u << 3;
inline constexpr std::uint16_t kFaultResetBit = 1u << 7;
// The canonical values a master writes for each command.
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kFaultReset = 0x0080;
}  // namespace controlword

namespace statusword {
inline constexpr std::uint16_t kReadyToSwitchOn = 1u << 0;
inline constexpr std::uint16_t kSwitchedOn = 1u << 1;
inline constexpr std::uint16_t kOperationEnabled = 1u << 2;
inline constexpr std::uint16_t kFault = 1u << 3;
inline constexpr std::uint16_t kVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kQuickStop = 1u << 5;  // active low: 0 while a quick stop runs
inline constexpr std::uint16_t kSwitchOnDisabled = 1u << 6;
inline constexpr std::uint16_t kWarning = 1u << 7;
inline constexpr std::uint16_t kRemote = 1u << 9;
inline constexpr std::uint16_t kTargetReached = 1u << 10;
inline constexpr std::uint16_t kInternalLimitActive = 1u << 11;
// Operation-mode specific bits in cyclic synchronous position mode.
inline constexpr std::uint16_t kCspFollowsTarget = 1u << 12;  // 0: target position ignored
inline constexpr std::uint16_t kCspFollowingError = 1u << 13;
}  // namespace statusword

// Error codes (0x603F) this emulation raises; CiA 402 / CiA 301 emergency error codes.
namespace error_code {
inline constexpr std::uint16_t kNone = 0x0000;
inline constexpr std::uint16_t kCommunication = 0x7500;   // fieldbus control lost (ESM left Op)
inline constexpr std::uint16_t kWatchdog = 0x8130;        // "life guard / heartbeat": frames missed
inline constexpr std::uint16_t kFollowingError = 0x8611;  // following error window and time-out
}  // namespace error_code

// `previous` is the controlword of the last cycle: fault reset needs a rising edge of bit 7.
Command decode_controlword(std::uint16_t controlword, std::uint16_t previous);

struct Transition {
  State next;
  int number;  // transition number of IEC 61800-7-201 (the last one if two run), -1 if none
};
// The transition a controlword command causes. Commands a state has no transition for leave it
// unchanged (number -1). Fault reaction active and Not ready to switch on ignore all commands.
Transition apply_command(State state, Command command, QuickStopOption quick_stop_option);

// Statusword bits 0-6 of a state (bit 4 voltage enabled and bit 5 quick stop as this drive sets
// them; the standard's patterns leave some of them "x").
std::uint16_t state_bits(State state);
// The state a statusword shows by the standard's masks; nullopt for a pattern that is none.
std::optional<State> decode_state(std::uint16_t statusword);

const char* to_string(State state);

}  // namespace mrtsltp::sim::ethercat
