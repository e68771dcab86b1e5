// The physics behind one emulated drive (ethercat::Axis): the drive's servo loops
// (ethercat::ServoLoop) on the encoder of rotor i of the MuJoCo robot, their torque applied to it
// by its motor actuator. Per bus cycle the drive gives the axis its CSP demand (command()); per
// physics substep the bench calls servo_step() before the robot steps, so the loops run at the
// inner rate with the encoder sampled at each substep's instant.
#pragma once

#include <cstdint>

#include "mrtsltp/sim/ethercat/axis.hpp"
#include "mrtsltp/sim/ethercat/parameters.hpp"
#include "mrtsltp/sim/ethercat/servo_loop.hpp"
#include "mrtsltp/sim/plant/robot.hpp"

namespace mrtsltp::sim {

class MujocoAxis final : public ethercat::Axis {
 public:
  // The axis starts braked where the rotor stands (a robot at power-on). `drive` are the
  // parameters of its drive (servo gains, encoder, gear); the loops' load inertia is the robot's
  // drive_inertia(joint). Throws std::invalid_argument for invalid gains.
  MujocoAxis(Robot& robot, int joint, const ethercat::DriveParameters& drive);

  // The encoder side: the rotor (motor angle / gear), rad and rad/s.
  double position() const override;
  double velocity() const override;
  // The loops' saturated torque demand of the latest step, N m (0 while disabled): what the
  // drive's limit bounds and its torque-limit bit reads.
  double torque() const override;
  void command(const ethercat::AxisCommand& command) override;
  // Power stage off: no torque, the holding brake holds the rotor where it is.
  void disable() override;
  // One inner step of the loops at the current encoder reading; sets the motor torque for the
  // coming physics substep. No allocation.
  void servo_step();
  // Fault injection: the axis jams for good (a collision), brake or not.
  void block();
  // The position demand at the current SYNC0 (the target of the cycle before), rad; where the
  // brake holds while disabled.
  double set_point() const;

 private:
  std::int64_t encoder_counts() const;

  Robot* robot_;
  int joint_;
  double counts_per_rad_;
  ethercat::ServoLoop loop_;
  bool powered_ = false;
  double held_position_ = 0;
};

}  // namespace mrtsltp::sim
