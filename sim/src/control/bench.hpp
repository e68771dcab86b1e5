// The simulated hardware of a run: the MuJoCo robot, one MujocoAxis per joint, and the EtherCAT
// master with its six drives; brought up to Operation enabled holding the path's start, then
// exchanging process data once per 1 ms cycle and stepping the physics at the drives' inner rate.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "mrtsltp/sim/ethercat/master.hpp"
#include "mrtsltp/sim/plant/mujoco_axis.hpp"
#include "mrtsltp/sim/plant/robot.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

// The parameters of the drive of axis i: the scenario's, with the plant's gear ratio and torque
// limit of that axis; the settings in counts keep their joint-side meaning on that gear.
ethercat::DriveParameters axis_drive_parameters(const Scenario& scenario, int axis);

class Bench {
 public:
  static constexpr int kAxes = Robot::kJoints;

  // Loads the model with the robot standing at `start`, held there by its brakes until the drives
  // are enabled (MujocoAxis::disable), so the drives latch exactly the start position; then
  // brings the bus to Op and the drives to Operation enabled. Throws std::runtime_error saying
  // which slave or drive is where if they do not get there within the start-up time-out (the run
  // then ends with RunEnd::Error), PhysicsDiverged if the physics blows up on the way. The
  // scenario's lost cycles count from the first cycle after start-up.
  Bench(const Scenario& scenario, const Eigen::VectorXd& start);
  Bench(const Bench&) = delete;  // the drives keep references to the axes
  Bench& operator=(const Bench&) = delete;

  // Buffer 4 -> RxPDO: the preset as target positions in counts, with the velocity offset from
  // its slope since the previous preset; then one bus cycle. Returns whether a frame came back.
  bool exchange(const Eigen::VectorXd& preset, const Eigen::VectorXd& previous_preset,
                double period);
  // One 1 ms cycle of physics: per substep, each drive's servo loops on its encoder, then one
  // MuJoCo step. Only joint positions and velocities are read from it (no kinematics of the final
  // state: nothing in the loop reads a body's or site's pose). Throws PhysicsDiverged.
  void step_physics();

  Robot& robot() { return robot_; }
  MujocoAxis& axis(int i) { return axes_[static_cast<std::size_t>(i)]; }
  ethercat::Master& master() { return *master_; }
  double counts_per_rad(int i) const { return counts_per_rad_[static_cast<std::size_t>(i)]; }

 private:
  // Sends `start` as every target for one cycle, and steps the physics.
  void hold(const Eigen::VectorXd& start);

  Robot robot_;
  std::vector<MujocoAxis> axes_;
  std::unique_ptr<ethercat::Master> master_;
  std::array<double, kAxes> counts_per_rad_{};
};

}  // namespace mrtsltp::sim
