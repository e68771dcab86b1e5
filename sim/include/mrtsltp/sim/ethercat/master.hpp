// The EtherCAT master of the emulated bus, and the bus itself: it owns the drives and the Link and
// runs one 1 ms cycle per call:
//
//   master.set_target(i, counts, ...);   // the controller's set-points for this cycle
//   CycleReport r = master.cycle();      // ESM steps, CiA 402 automaton, frame out, drives' SYNC0,
//                                        // frame back; no allocation
//   master.input(i);                     // TxPDO last received (what the controller may use)
//   ... then the physics steps one cycle.
//
// Start-up. request_state(AlState::kOp) takes every slave Init -> Pre-Op -> Safe-Op -> Op, one step
// per cycle (AL control writes are acyclic register accesses: immediate, never delayed or lost).
// It asks for Op only after a frame has come back showing the slave's Safe-Op working counter (1),
// i.e. after the slave has seen outputs. An ESM error stops a slave; request_state() again
// acknowledges it. enable() then runs the CiA 402 sequence on every drive from its last received
// statusword: Shutdown 0x06, Switch on 0x07, Enable operation 0x0F (fault reset is never
// automatic: reset_faults()). Until a drive reports Operation enabled with bit 12 (following the
// target), the master sends its position actual value as the target (the standard procedure) and
// overwrites the controller's target with it, so that the controller takes over from where the
// axis is; after that it sends the controller's set-points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "mrtsltp/sim/ethercat/drive.hpp"
#include "mrtsltp/sim/ethercat/esm.hpp"
#include "mrtsltp/sim/ethercat/link.hpp"
#include "mrtsltp/sim/ethercat/parameters.hpp"
#include "mrtsltp/sim/ethercat/pdo.hpp"

namespace mrtsltp::sim::ethercat {

// What the master received in one cycle.
struct CycleReport {
  std::uint64_t cycle = 0;                     // master cycle number, from 0
  bool frame_received = false;                 // false: lost, late, or none sent early enough
  std::uint64_t frame_sent_cycle = 0;          // the cycle the received frame was sent in
  std::uint16_t working_counter = 0;           // of the received frame, 0 if none
  std::uint16_t expected_working_counter = 0;  // 3 per drive: all in Op
};

class Master {
 public:
  Master(const BusParameters& parameters, std::vector<Drive> drives);

  std::size_t size() const { return drives_.size(); }

  // ESM target for every slave; also acknowledges any ESM error. Default: Init.
  void request_state(AlState state);
  // CiA 402 request for every drive. Default: disable (Disable voltage, 0x00).
  void enable();
  void disable();
  void quick_stop();
  // One rising edge of bit 7 to each drive that reports Fault.
  void reset_faults();

  // The controller's set-points for drive `axis`, sent while it follows its target.
  void set_target(std::size_t axis, std::int32_t position_counts,
                  std::int32_t velocity_offset_counts_s = 0,
                  std::int16_t torque_offset_permille = 0);

  CycleReport cycle();
  // Fault injection: the frames of the next `count` cycles are lost.
  void lose_frames(std::uint64_t count) { link_.lose_frames(cycle_, count); }
  // Frames sent in these master cycles are lost, in place of BusParameters::lost_cycles
  // (Link::set_lost_cycles). Allocates: call it outside the cycle.
  void set_lost_cycles(std::vector<std::uint64_t> cycles) {
    link_.set_lost_cycles(std::move(cycles));
  }

  const TxPdo& input(std::size_t axis) const { return slaves_[axis].input; }
  const RxPdo& output(std::size_t axis) const { return slaves_[axis].output; }  // last sent
  const AlStatus& al_status(std::size_t axis) const { return slaves_[axis].al; }
  bool operational() const;  // every slave reports Op without error
  bool enabled() const;      // every drive's last input: Operation enabled, following the target
  const Drive& drive(std::size_t axis) const { return drives_[axis]; }
  std::uint64_t cycles() const { return cycle_; }

 private:
  enum class Request : std::uint8_t { kDisable, kEnable, kQuickStop };

  struct Slave {
    AlStatus al;
    bool acknowledge = false;   // acknowledge the ESM error at the next step
    bool safe_op_seen = false;  // a frame came back with the Safe-Op working counter
    bool input_valid = false;   // `input` came from the drive, not the default
    bool reset_fault = false;
    TxPdo input;
    RxPdo output;
    RxPdo set_point;  // the controller's
  };

  void step_esm(std::size_t i);
  void build_output(std::size_t i);
  std::uint16_t controlword_for(std::size_t i) const;

  std::vector<Drive> drives_;
  std::vector<Slave> slaves_;
  Link link_;
  AlState requested_state_ = AlState::kInit;
  Request request_ = Request::kDisable;
  std::uint64_t cycle_ = 0;
};

}  // namespace mrtsltp::sim::ethercat
