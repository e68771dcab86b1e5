#include "mrtsltp/sim/mujoco_axis.hpp"

namespace mrtsltp::sim {

double MujocoAxis::position() const { return robot_->joint_positions()(joint_); }

double MujocoAxis::velocity() const { return robot_->joint_velocities()(joint_); }

double MujocoAxis::torque() const { return robot_->actuator_forces()(joint_) + feedforward_torque_; }

void MujocoAxis::command(const ethercat::AxisCommand& command) {
  braked_ = false;
  set_point_ = command.position_rad;
  Vector6d ctrl = robot_->ctrl();
  const double kp = robot_->servo_kp(joint_), kv = robot_->servo_kv(joint_);
  ctrl(joint_) = command.position_rad + (kp > 0 ? kv / kp : 0.0) * command.velocity_ff_rad_s;
  robot_->set_ctrl(ctrl);
  robot_->set_force_limit(joint_, command.torque_limit_nm);
  feedforward_torque_ = command.torque_ff_nm;
  robot_->set_feedforward_torque(joint_, feedforward_torque_);
}

void MujocoAxis::disable() {
  if (!braked_) held_position_ = position();  // the brake holds where the power stage went off
  braked_ = true;
  Vector6d ctrl = robot_->ctrl();
  ctrl(joint_) = held_position_;
  set_point_ = held_position_;
  robot_->set_ctrl(ctrl);
  feedforward_torque_ = 0;
  robot_->set_feedforward_torque(joint_, 0);
}

}  // namespace mrtsltp::sim
