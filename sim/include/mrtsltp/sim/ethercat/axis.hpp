// The physics behind one drive, as the drive sees it: a motor + gear + encoder that it can command
// and read. A colleague implements it on top of the MuJoCo position servo; the tests use a fake.
// All quantities are at the joint (after the gear): radians, rad/s, Nm.
#pragma once

namespace mrtsltp::sim::ethercat {

// What the drive's position loop asks of the servo for the coming cycle.
struct AxisCommand {
  double position_rad = 0.0;       // position set-point, joint side, continuous (never wrapped)
  double velocity_ff_rad_s = 0.0;  // velocity feedforward, rad/s (0 when not used)
  double torque_ff_nm = 0.0;       // torque feedforward, Nm, already within +-torque_limit_nm
  double torque_limit_nm = 0.0;    // Nm; the servo keeps |applied torque| <= this (0x6072)
};

class Axis {
 public:
  virtual ~Axis() = default;
  virtual double position() const = 0;  // rad, joint side, continuous; the drive quantises it
  virtual double velocity() const = 0;  // rad/s
  virtual double torque() const = 0;    // Nm applied during the last step (after the limit)
  // Power stage on: servo to `command` until the next call. Called every cycle while enabled.
  virtual void command(const AxisCommand& command) = 0;
  // Power stage off. A robot axis holds its holding brake here; the implementation decides.
  virtual void disable() = 0;
};

}  // namespace mrtsltp::sim::ethercat
