// The CiA 402 state machine against the IEC 61800-7-201 tables: controlword command coding, the
// transition table (every state x every command), and the statusword state patterns. The expected
// values are written out from the standard here, not derived from the implementation.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>

#include "mrtsltp/sim/ethercat/cia402.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

using C = Command;
using S = State;

constexpr S kStates[kStateCount] = {
    S::kNotReadyToSwitchOn, S::kSwitchOnDisabled, S::kReadyToSwitchOn,     S::kSwitchedOn,
    S::kOperationEnabled,   S::kQuickStopActive,  S::kFaultReactionActive, S::kFault};
constexpr C kCommands[kCommandCount] = {
    C::kNone,           C::kShutdown,  C::kSwitchOn,  C::kEnableOperation,
    C::kDisableVoltage, C::kQuickStop, C::kFaultReset};

// Statusword patterns (mask, value) of IEC 61800-7-201 / CiA 402-2 table "State coding".
struct Pattern {
  std::uint16_t mask, value;
};
Pattern pattern(S s) {
  switch (s) {
    case S::kNotReadyToSwitchOn: return {0x4F, 0x00};   // xxxx xxxx x0xx 0000
    case S::kSwitchOnDisabled: return {0x4F, 0x40};     // xxxx xxxx x1xx 0000
    case S::kReadyToSwitchOn: return {0x6F, 0x21};      // xxxx xxxx x01x 0001
    case S::kSwitchedOn: return {0x6F, 0x23};           // xxxx xxxx x01x 0011
    case S::kOperationEnabled: return {0x6F, 0x27};     // xxxx xxxx x01x 0111
    case S::kQuickStopActive: return {0x6F, 0x07};      // xxxx xxxx x00x 0111
    case S::kFaultReactionActive: return {0x4F, 0x0F};  // xxxx xxxx x0xx 1111
    case S::kFault: return {0x4F, 0x08};                // xxxx xxxx x0xx 1000
  }
  return {0, 0xFFFF};
}

TEST(EthercatCia402, ControlwordCommandCoding) {
  struct Row {
    std::uint16_t cw, previous;
    C expected;
  };
  const Row rows[] = {
      {0x0006, 0, C::kShutdown},
      {0x000E, 0, C::kShutdown},  // bit 3 is "x"
      {0x0007, 0, C::kSwitchOn},
      {0x000F, 0, C::kEnableOperation},
      {0x0000, 0, C::kDisableVoltage},
      {0x0001, 0, C::kDisableVoltage},
      {0x0004, 0, C::kDisableVoltage},
      {0x0005, 0, C::kDisableVoltage},
      {0x000D, 0, C::kDisableVoltage},
      {0x0009, 0, C::kDisableVoltage},
      {0x0002, 0, C::kQuickStop},
      {0x0003, 0, C::kQuickStop},
      {0x000A, 0, C::kQuickStop},
      {0x000B, 0, C::kQuickStop},
      {0x0080, 0x0000, C::kFaultReset},  // rising edge of bit 7
      {0x008F, 0x000F, C::kFaultReset},  // the edge wins whatever bits 0-3 say
      {0x0080, 0x0080, C::kNone},        // bit 7 held high: no command at all
      {0x008F, 0x0080, C::kNone},
      {0x0006, 0x0080, C::kShutdown},    // bit 7 falling: the other bits count again
      {0x010F, 0, C::kEnableOperation},  // bits 8-15 (halt, manufacturer) do not change the command
  };
  for (const Row& r : rows) {
    EXPECT_EQ(decode_controlword(r.cw, r.previous), r.expected)
        << std::hex << "controlword 0x" << r.cw << " after 0x" << r.previous;
  }
}

// Expected next state and transition number for every state x every command (option code 2).
struct Expected {
  S next;
  int number;
};
Expected expected(S s, C c) {
  const Expected stay{s, -1};
  switch (s) {
    case S::kNotReadyToSwitchOn: return stay;
    case S::kSwitchOnDisabled: return c == C::kShutdown ? Expected{S::kReadyToSwitchOn, 2} : stay;
    case S::kReadyToSwitchOn:
      if (c == C::kSwitchOn) return {S::kSwitchedOn, 3};
      if (c == C::kEnableOperation) return {S::kOperationEnabled, 4};  // 3 + 4
      if (c == C::kDisableVoltage || c == C::kQuickStop) return {S::kSwitchOnDisabled, 7};
      return stay;
    case S::kSwitchedOn:
      if (c == C::kEnableOperation) return {S::kOperationEnabled, 4};
      if (c == C::kShutdown) return {S::kReadyToSwitchOn, 6};
      if (c == C::kDisableVoltage || c == C::kQuickStop) return {S::kSwitchOnDisabled, 10};
      return stay;
    case S::kOperationEnabled:
      if (c == C::kSwitchOn) return {S::kSwitchedOn, 5};
      if (c == C::kShutdown) return {S::kReadyToSwitchOn, 8};
      if (c == C::kDisableVoltage) return {S::kSwitchOnDisabled, 9};
      if (c == C::kQuickStop) return {S::kQuickStopActive, 11};
      return stay;
    case S::kQuickStopActive:
      return c == C::kDisableVoltage ? Expected{S::kSwitchOnDisabled, 12} : stay;
    case S::kFaultReactionActive: return stay;
    case S::kFault: return c == C::kFaultReset ? Expected{S::kSwitchOnDisabled, 15} : stay;
  }
  return stay;
}

TEST(EthercatCia402, TransitionTableEveryStateTimesEveryCommand) {
  int transitions = 0;
  for (S s : kStates) {
    for (C c : kCommands) {
      const Transition t = apply_command(s, c, QuickStopOption::kRampThenSwitchOnDisabled);
      const Expected e = expected(s, c);
      EXPECT_EQ(t.next, e.next) << to_string(s) << " x command " << static_cast<int>(c);
      EXPECT_EQ(t.number, e.number) << to_string(s) << " x command " << static_cast<int>(c);
      transitions += t.number >= 0 ? 1 : 0;
    }
  }
  // 2, 3, 3+4, 4, 5, 6, 7 (x2), 8, 9, 10 (x2), 11, 12, 15: the command-driven entries.
  EXPECT_EQ(transitions, 15);
}

TEST(EthercatCia402, Transition16OnlyWithAStayInQuickStopOptionCode) {
  for (C c : kCommands) {
    const Transition stay = apply_command(S::kQuickStopActive, c, QuickStopOption::kRampAndStay);
    if (c == C::kEnableOperation) {
      EXPECT_EQ(stay.next, S::kOperationEnabled);
      EXPECT_EQ(stay.number, 16);
    } else {
      EXPECT_EQ(stay.next, expected(S::kQuickStopActive, c).next);
    }
  }
  EXPECT_EQ(apply_command(S::kQuickStopActive, C::kEnableOperation,
                          QuickStopOption::kRampThenSwitchOnDisabled)
                .next,
            S::kQuickStopActive);
}

TEST(EthercatCia402, StatuswordPatternsMatchTheStandardAndDecodeBack) {
  for (S s : kStates) {
    const std::uint16_t bits = state_bits(s);
    const Pattern p = pattern(s);
    EXPECT_EQ(bits & p.mask, p.value) << to_string(s);
    EXPECT_EQ(bits & ~0x7Fu, 0u) << to_string(s) << ": only bits 0-6 encode the state";
    EXPECT_EQ(decode_state(bits), s) << to_string(s);
    // With every other bit (7-15) set, the state still decodes: only the masks matter.
    EXPECT_EQ(decode_state(static_cast<std::uint16_t>(bits | 0xFF80)), s) << to_string(s);
    // Each state's bits match no other state's pattern.
    for (S other : kStates) {
      if (other == s) continue;
      EXPECT_NE(bits & pattern(other).mask, pattern(other).value)
          << to_string(s) << " also matches " << to_string(other);
    }
  }
  // Bit 5 (quick stop, active low) decides between Operation enabled and Quick stop active.
  EXPECT_EQ(decode_state(0x0027), S::kOperationEnabled);
  EXPECT_EQ(decode_state(0x0007), S::kQuickStopActive);
  EXPECT_EQ(decode_state(0x0001), std::nullopt);  // Ready to switch on needs bit 5 set
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
