// The simulated robot: an MJCF model (models/robot6.xml) loaded into MuJoCo 2.2, its joints j1..j6
// and position servos act1..act6 mapped by name, stepped one 1 ms control period at a time (the
// paper's communication task, section 5.1) as N physics sub-steps.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "mrtsltp/robot/kinematics.hpp"

namespace mrtsltp::sim {

// The model cannot be loaded or lacks a joint, actuator or site this class needs; the message has
// the file name and MuJoCo's own message.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Robot {
 public:
  static constexpr int kJoints = 6;
  static constexpr double kControlPeriod = 0.001;  // s, the communication task's cycle

  // Loads the MJCF and sets the physics timestep to kControlPeriod / substeps. Starts at the
  // model's reference configuration (all joints 0), at rest, ctrl 0. Throws ModelError, or
  // std::invalid_argument if substeps < 1.
  explicit Robot(const std::string& mjcf_path, int substeps = 1);

  Robot(Robot&&) noexcept = default;
  Robot& operator=(Robot&&) noexcept = default;
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;
  ~Robot() = default;

  const std::string& path() const { return path_; }
  int substeps() const { return substeps_; }
  double time() const { return data_->time; }

  // Joint state, radians and rad/s, in the order j1..j6. Setting recomputes the derived
  // quantities (site positions, actuator forces) for the new state. Throws std::invalid_argument
  // for a non-finite value.
  robot::Vector6d joint_positions() const;
  robot::Vector6d joint_velocities() const;
  void set_joint_positions(const robot::Vector6d& q);
  void set_joint_velocities(const robot::Vector6d& qdot);

  // Servo set points act1..act6 (radians) and the torques the actuators applied in the latest
  // physics step (N m; after the force limits).
  void set_ctrl(const robot::Vector6d& ctrl);
  robot::Vector6d ctrl() const;
  robot::Vector6d actuator_forces() const;

  // Position servo gains of joint i (0-based): force = kp (ctrl - q) - kv qdot. Throws
  // std::invalid_argument for a bad index or negative/non-finite gains, ModelError if the actuator
  // is not an affine position servo.
  void set_servo_gains(int joint, double kp, double kv);
  double servo_kp(int joint) const;
  double servo_kv(int joint) const;

  // Joint torque added to the servo's in the coming steps (the drive's torque feedforward), N m.
  void set_feedforward_torque(int joint, double torque_nm);
  // Limits the servo's force to +-min(limit, the model's forcerange) (the drive's max torque);
  // force_limit is that bound.
  void set_force_limit(int joint, double limit_nm);
  double force_limit(int joint) const;
  // A joint held rigidly (a very large joint damping, which the implicit integrator keeps
  // stable): the motor's holding brake while its drive is off, or, for good, a collision
  // (fault injection: the servo cannot follow and the drive trips on following error).
  void set_joint_held(int joint, bool held);

  // One control period: `substeps` calls of mj_step, then the kinematics at the final state so that
  // tcp_* describe the state the period ended in. Allocation-free. Throws std::runtime_error if
  // MuJoCo flags the state as diverged (bad accelerations).
  void step();

  // The tool-centre site "tcp" in the world (= DH base) frame, millimetres.
  Eigen::Vector3d tcp_position_mm() const;
  Eigen::Isometry3d tcp_pose_mm() const;

  // For rendering and inspection.
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  int checked_joint(int joint) const;

  std::string path_;
  int substeps_ = 1;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::array<int, kJoints> qpos_adr_{};
  std::array<int, kJoints> dof_adr_{};
  std::array<int, kJoints> actuator_{};
  std::array<double, kJoints> model_force_limit_{};  // the MJCF's forcerange bound, N m
  std::array<double, kJoints> model_damping_{};      // the MJCF's joint damping, N m s/rad
  int tcp_site_ = -1;
};

}  // namespace mrtsltp::sim
