// Test doubles for the EtherCAT emulation: an ideal axis (reaches each commanded position by the
// next cycle, or stays put when blocked), and helpers that drive a Drive by hand.
#pragma once

#include <cstdint>

#include "mrtsltp/sim/ethercat/axis.hpp"
#include "mrtsltp/sim/ethercat/drive.hpp"
#include "mrtsltp/sim/ethercat/pdo.hpp"

namespace mrtsltp::sim::ethercat::testing {

class FakeAxis : public Axis {
 public:
  double position() const override { return position_rad; }
  double velocity() const override { return velocity_rad_s; }
  double torque() const override { return torque_nm; }
  void command(const AxisCommand& c) override {
    last = c;
    powered = true;
    ++commands;
  }
  void disable() override {
    powered = false;
    ++disables;
  }
  // The "physics" of one cycle: an ideal servo, unless blocked (a jammed joint).
  void step(double dt) {
    if (powered && !blocked) {
      velocity_rad_s = (last.position_rad - position_rad) / dt;
      position_rad = last.position_rad;
    } else {
      velocity_rad_s = 0.0;
    }
  }

  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  double torque_nm = 0.0;
  bool blocked = false;
  bool powered = false;
  AxisCommand last{};
  int commands = 0;
  int disables = 0;
};

inline RxPdoBytes rx(std::uint16_t controlword, std::int32_t target = 0,
                     std::int8_t mode = kModeCyclicSynchronousPosition,
                     std::int32_t velocity_offset = 0, std::int16_t torque_offset = 0) {
  RxPdo p;
  p.controlword = controlword;
  p.target_position = target;
  p.velocity_offset = velocity_offset;
  p.torque_offset = torque_offset;
  p.modes_of_operation = mode;
  return encode(p);
}

// Takes a drive Init -> Pre-Op -> Safe-Op (one cycle with a frame) -> Op, as a master would.
inline void to_op(Drive& drive, FakeAxis& axis, std::int32_t target = 0) {
  drive.write_al_control(0x02);
  drive.write_al_control(0x04);
  const RxPdoBytes idle = rx(0x0000, target);
  drive.cycle(&idle);
  axis.step(drive.parameters().cycle_time_s);
  drive.write_al_control(0x08);
}

// One cycle with the given RxPDO, then the physics.
inline TxPdo run(Drive& drive, FakeAxis& axis, const RxPdoBytes& outputs) {
  drive.cycle(&outputs);
  axis.step(drive.parameters().cycle_time_s);
  return drive.status();
}

}  // namespace mrtsltp::sim::ethercat::testing
