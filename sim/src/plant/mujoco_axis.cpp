#include "mrtsltp/sim/plant/mujoco_axis.hpp"

#include "mrtsltp/sim/ethercat/counts.hpp"

namespace mrtsltp::sim {

MujocoAxis::MujocoAxis(Robot& robot, int joint, const ethercat::DriveParameters& drive)
    : robot_(&robot),
      joint_(joint),
      counts_per_rad_(ethercat::counts_per_rad(drive.encoder_bits, drive.gear_ratio)),
      loop_(drive.servo, drive.cycle_time_s, robot.drive_inertia(joint), counts_per_rad_),
      held_position_(robot.motor_position(joint)) {
  disable();
}

std::int64_t MujocoAxis::encoder_counts() const {
  return ethercat::to_counts(robot_->motor_position(joint_), counts_per_rad_);
}

double MujocoAxis::position() const { return robot_->motor_position(joint_); }

double MujocoAxis::velocity() const { return robot_->motor_velocity(joint_); }

double MujocoAxis::torque() const { return powered_ ? loop_.torque_demand_nm() : 0.0; }

void MujocoAxis::command(const ethercat::AxisCommand& command) {
  if (!powered_) {  // power stage on: the brake releases, the loops start where the rotor is
    robot_->set_brake(joint_, false);
    loop_.start(encoder_counts());
    powered_ = true;
  }
  loop_.set_demand({command.position_rad, command.velocity_ff_rad_s, command.torque_ff_nm,
                    command.torque_limit_nm});
}

void MujocoAxis::servo_step() {
  robot_->set_motor_torque(joint_, powered_ ? loop_.step(encoder_counts()) : 0.0);
}

void MujocoAxis::disable() {
  if (powered_) held_position_ = position();
  powered_ = false;
  robot_->set_motor_torque(joint_, 0.0);
  robot_->set_brake(joint_, true);
}

void MujocoAxis::block() { robot_->set_jammed(joint_); }

double MujocoAxis::set_point() const {
  return powered_ ? loop_.sync_reference_rad() : held_position_;
}

}  // namespace mrtsltp::sim
