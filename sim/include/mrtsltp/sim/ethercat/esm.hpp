// The EtherCAT state machine of one slave (ETG.1000.6 section 6.4, "ESM"), as seen through its AL
// control (0x0120) and AL status (0x0130, code 0x0134) registers.
//
//   Init <-> Pre-Op <-> Safe-Op <-> Op      up one step at a time; down to any lower state
//   Init -> Pre-Op       mailbox up (here: nothing to check)
//   Pre-Op -> Safe-Op    process data configured; inputs valid from now on
//   Safe-Op -> Op        only after a frame has delivered outputs in Safe-Op (else 0x0019)
//   Op -> Safe-Op + Err  the drive's watchdog expired (0x001B), see Drive
// A refused request sets the error indication (bit 4 of AL status) and the AL status code; the
// slave then ignores AL control writes until one carries the acknowledge bit (bit 4), which clears
// the error before the requested state is processed.
#pragma once

#include <cstdint>

namespace mrtsltp::sim::ethercat {

enum class AlState : std::uint8_t {
  kInit = 0x01,
  kPreOp = 0x02,
  kBoot = 0x03,  // bootstrap: not supported (0x0013)
  kSafeOp = 0x04,
  kOp = 0x08,
};

inline constexpr std::uint8_t kAlErrorBit = 0x10;  // AL status: error; AL control: acknowledge

namespace al_status_code {
inline constexpr std::uint16_t kNoError = 0x0000;
inline constexpr std::uint16_t kInvalidStateChange = 0x0011;
inline constexpr std::uint16_t kUnknownState = 0x0012;
inline constexpr std::uint16_t kBootstrapNotSupported = 0x0013;
inline constexpr std::uint16_t kNoValidOutputs = 0x0019;
inline constexpr std::uint16_t kSyncManagerWatchdog = 0x001B;
}  // namespace al_status_code

struct AlStatus {
  AlState state = AlState::kInit;
  bool error = false;
  std::uint16_t code = al_status_code::kNoError;

  std::uint8_t register_value() const {  // AL status register 0x0130
    return static_cast<std::uint8_t>(static_cast<std::uint8_t>(state) | (error ? kAlErrorBit : 0));
  }
};

class Esm {
 public:
  // A write to AL control: requested state in bits 0-3, error acknowledge in bit 4.
  void write_control(std::uint8_t al_control);
  // A frame passed the slave. In Safe-Op this validates the outputs for the step to Op.
  void frame_received();
  // The drive's watchdog expired: Op falls back to Safe-Op with AL status code 0x001B.
  void watchdog_expired();

  const AlStatus& status() const { return status_; }
  bool inputs_valid() const { return state() == AlState::kSafeOp || state() == AlState::kOp; }
  bool outputs_valid() const { return state() == AlState::kOp; }
  // Working counter increment for the process data datagram (LRW): +1 for reading the inputs
  // (Safe-Op, Op), +2 for writing the outputs (Op).
  std::uint8_t working_counter() const;

 private:
  AlState state() const { return status_.state; }
  void enter(AlState state);
  void refuse(std::uint16_t code);

  AlStatus status_;
  bool outputs_received_ = false;  // a frame reached the slave since it entered Safe-Op
};

}  // namespace mrtsltp::sim::ethercat
