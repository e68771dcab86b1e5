// One emulated EtherCAT CiA 402 servo drive in cyclic synchronous position mode (CSP, mode 8): the
// slave's ESM, the CiA 402 state machine, the position demand it gives its Axis, and the
// supervision (following error, watchdog, loss of fieldbus control) that faults it.
//
// Each SYNC0 period the bus calls cycle() once, with the newest RxPDO that reached the drive in
// that period or none. In order, the drive then:
//   1. takes the outputs (Op only) or counts a missed frame: more than max_missed_frames in a row
//      trip the watchdog (fault 0x8130, ESM Op -> Safe-Op + 0x001B); the ESM leaving Op while the
//      axis is under control faults with 0x7500;
//   2. reads the encoder (the axis position, rounded to counts);
//   3. checks the following error: the position it commanded last cycle minus the one reached.
//      Above the window for longer than the time-out: fault 0x8611 and statusword bit 13;
//   4. runs the state machine: a pending fault first (13), else the controlword's command;
//   5. commands or disables the axis for the state: Operation enabled follows the target (with the
//      safe-enable rule below), Quick stop active and Fault reaction active ramp down on the quick
//      stop deceleration and then make transitions 12 / 14;
//   6. latches the TxPDO that the next passing frame picks up.
//
// Safe enable. On every transition into Operation enabled (4, 16) the drive latches its position
// actual value and commands exactly that. It takes a target only once one lies within
// enable_window_counts of the latched position; until then it holds, reports bit 12 = 0 (target
// position ignored) and the warning bit. After that it follows every target. A master that copies
// position actual into the target before enabling (the standard procedure) is followed from the
// first cycle; a stale target (the classic bug: a jump on enable) is never executed.
#pragma once

#include <cstdint>

#include "mrtsltp/sim/ethercat/axis.hpp"
#include "mrtsltp/sim/ethercat/cia402.hpp"
#include "mrtsltp/sim/ethercat/esm.hpp"
#include "mrtsltp/sim/ethercat/parameters.hpp"
#include "mrtsltp/sim/ethercat/pdo.hpp"

namespace mrtsltp::sim::ethercat {

class Drive {
 public:
  // Throws std::invalid_argument on invalid parameters. `axis` must outlive the drive.
  Drive(const DriveParameters& parameters, Axis& axis);

  // ESM register access (the master's acyclic datagrams). Takes effect at once.
  void write_al_control(std::uint8_t al_control) { esm_.write_control(al_control); }
  const AlStatus& al_status() const { return esm_.status(); }
  std::uint8_t working_counter() const { return esm_.working_counter(); }

  // One SYNC0 period. `outputs` is the newest RxPDO delivered in this period, nullptr if none.
  // No allocation.
  void cycle(const RxPdoBytes* outputs);
  // The TxPDO latched by the last cycle: what a passing frame picks up.
  const TxPdoBytes& inputs() const { return inputs_bytes_; }

  // The drive's own view, for tests and recording; a master sees only the TxPDO.
  State state() const { return state_; }
  const TxPdo& status() const { return inputs_; }
  const DriveParameters& parameters() const { return parameters_; }
  double counts_per_rad() const { return counts_per_rad_; }

 private:
  void take_outputs(const RxPdoBytes* outputs);
  void check_following_error(std::int64_t actual);
  void step_state_machine();
  // `entered`: the state machine changed state in this cycle.
  void drive_axis(std::int64_t actual, bool entered);
  void follow_target();
  double ramp_step();  // the next position on the quick stop ramp
  void command_axis(double position_rad, double velocity_ff_rad_s, double torque_ff_nm);
  void disable_axis();
  void raise_fault(std::uint16_t code);
  void latch_inputs(std::int64_t actual);

  DriveParameters parameters_;
  Axis* axis_;
  double counts_per_rad_;
  std::uint32_t following_error_timeout_cycles_;
  std::uint32_t position_window_time_cycles_;

  Esm esm_;
  State state_ = State::kNotReadyToSwitchOn;

  RxPdo outputs_;               // the last RxPDO taken in Op
  bool outputs_valid_ = false;  // one has been taken since the ESM entered Op
  std::uint16_t last_controlword_ = 0;
  std::uint32_t missed_frames_ = 0;  // consecutive cycles in Op without a frame
  std::int8_t mode_display_ = kModeNone;
  bool mode_rejected_ = false;  // the master asked for a mode other than CSP

  bool controlling_ = false;            // the axis was commanded (not disabled) last cycle
  double demand_rad_ = 0.0;             // the position commanded last cycle
  double demand_velocity_rad_s_ = 0.0;  // its rate of change
  double ramp_velocity_rad_s_ = 0.0;    // quick stop / fault reaction ramp
  std::int64_t latched_counts_ = 0;     // safe enable: position actual at the enable transition
  bool follows_target_ = false;         // safe enable: a coherent target has been seen

  std::int64_t following_error_counts_ = 0;
  std::uint32_t over_window_cycles_ = 0;
  bool following_error_ = false;  // statusword bit 13, latched until fault reset
  std::uint32_t in_window_cycles_ = 0;
  std::uint16_t pending_fault_ = error_code::kNone;
  std::uint16_t error_code_ = error_code::kNone;

  TxPdo inputs_;
  TxPdoBytes inputs_bytes_{};
};

}  // namespace mrtsltp::sim::ethercat
