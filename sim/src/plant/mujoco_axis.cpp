#include "mrtsltp/sim/plant/mujoco_axis.hpp"

#include <algorithm>

namespace mrtsltp::sim {

MujocoAxis::MujocoAxis(Robot& robot, int joint) : robot_(&robot), joint_(joint) { disable(); }

void MujocoAxis::block() {
  blocked_ = true;
  robot_->set_joint_held(joint_, true);
}

double MujocoAxis::position() const { return robot_->joint_positions()(joint_); }

double MujocoAxis::velocity() const { return robot_->joint_velocities()(joint_); }

double MujocoAxis::torque() const {
  return robot_->actuator_forces()(joint_) + feedforward_torque_;
}

void MujocoAxis::command(const ethercat::AxisCommand& command) {
  if (braked_) robot_->set_joint_held(joint_, blocked_);  // power stage on: the brake releases
  braked_ = false;
  set_point_ = command.position_rad;
  robot::Vector6d ctrl = robot_->ctrl();
  const double kp = robot_->servo_kp(joint_), kv = robot_->servo_kv(joint_);
  ctrl(joint_) = command.position_rad + (kp > 0 ? kv / kp : 0.0) * command.velocity_ff_rad_s;
  robot_->set_ctrl(ctrl);
  robot_->set_force_limit(joint_, command.torque_limit_nm);
  // The integral action of the drive's velocity loop (PI in every servo drive): without it gravity
  // leaves a static sag of a few 1e-4 rad. KI = KP / T_i. The integral and the feedforward act as
  // an applied joint torque, outside the actuator's force limit, so they are held to that limit
  // themselves (anti-windup).
  const double error = command.position_rad - position();
  const double limit = robot_->force_limit(joint_);
  integral_torque_ = std::clamp(
      integral_torque_ + kp * error * Robot::kControlPeriod / kIntegralTime, -limit, limit);
  feedforward_torque_ = std::clamp(command.torque_ff_nm + integral_torque_, -limit, limit);
  robot_->set_feedforward_torque(joint_, feedforward_torque_);
}

void MujocoAxis::disable() {
  integral_torque_ = 0;
  if (!braked_) {
    held_position_ = position();  // the brake holds where the power stage went off
    robot_->set_joint_held(joint_, true);
  }
  braked_ = true;
  robot::Vector6d ctrl = robot_->ctrl();
  ctrl(joint_) = held_position_;
  set_point_ = held_position_;
  robot_->set_ctrl(ctrl);
  feedforward_torque_ = 0;
  robot_->set_feedforward_torque(joint_, 0);
}

}  // namespace mrtsltp::sim
