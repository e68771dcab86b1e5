// The physics behind one emulated drive: a joint of the MuJoCo robot and its position servo
// (ethercat::Axis). The drive's position set-point becomes the servo's ctrl; its velocity
// feedforward enters as ctrl = q_ref + (KV / KP) v_ff, so that the servo's damping term acts on the
// velocity error (KP (q_ref - q) + KV (v_ff - qdot)); an integral term KP / T_i of the position
// error stands for the drive's PI velocity loop; its torque feedforward is a joint torque; its
// torque limit bounds the servo's force.
#pragma once

#include "mrtsltp/sim/ethercat/axis.hpp"
#include "mrtsltp/sim/plant/robot.hpp"

namespace mrtsltp::sim {

class MujocoAxis final : public ethercat::Axis {
 public:
  // The axis starts braked where the joint stands (a robot at power-on).
  MujocoAxis(Robot& robot, int joint);

  double position() const override;
  double velocity() const override;
  double torque() const override;
  void command(const ethercat::AxisCommand& command) override;
  // Power stage off: the holding brake engages and holds the joint where it is.
  void disable() override;
  // Fault injection: the joint is blocked for good (a collision), brake or not.
  void block();
  // The position set-point of the current cycle (what the servo was last told to reach), rad.
  double set_point() const { return set_point_; }

 private:
  Robot* robot_;
  int joint_;
  // T_i = 1/30 s: the integral corner at about 5 Hz, a tenth of the 45 Hz position loop, removes
  // the gravity sag without overshoot (docs/simulation.md, tracking study).
  static constexpr double kIntegralTime = 1.0 / 30;
  double feedforward_torque_ = 0;
  double integral_torque_ = 0;
  double set_point_ = 0;
  bool braked_ = false;
  bool blocked_ = false;
  double held_position_ = 0;
};

}  // namespace mrtsltp::sim
