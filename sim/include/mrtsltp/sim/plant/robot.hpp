// The simulated robot: an MJCF model (models/robot6.xml) loaded into MuJoCo 2.2, with per axis a
// motor rotor m1..m6 driven by a torque actuator act1..act6 and, through the reducer (a fixed
// tendon twist1..twist6 with stiffness and damping), the link joint j1..j6. The plant parameters
// (rotor inertia x gear^2 as armature, friction on the rotor, reducer spring-damper, payload) are
// applied at load. The physics steps at the drives' inner rate: `substeps` steps per 1 ms cycle.
//
// Positions are joint-side radians on both sides of the reducer: a rotor's coordinate is the
// motor angle divided by the gear ratio, so that with a rigid reducer rotor and link agree.
// On the paper's bench (motors without load) only the rotors are simulated: the links carry no
// dynamics and are set to the rotor angles after every step (what the drawn arm and the tool
// point then show is the forward kinematics of the motors, as the paper computed its errors).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/sim/scenario/plant.hpp"

namespace mrtsltp::sim {

// The model cannot be loaded or lacks a joint, actuator, tendon, body or site this class needs;
// the message has the file name and MuJoCo's own message.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// MuJoCo flagged the state as diverged (its instability warnings): the run ends as a fault.
class PhysicsDiverged : public std::runtime_error {
 public:
  PhysicsDiverged(const std::string& what, double time_s)
      : std::runtime_error(what), time_s_(time_s) {}
  double time_s() const { return time_s_; }

 private:
  double time_s_;
};

class Robot {
 public:
  static constexpr int kJoints = 6;
  static constexpr double kControlPeriod = 0.001;  // s, the communication task's cycle

  // Loads the MJCF, applies `plant` and sets the physics timestep to kControlPeriod / substeps.
  // Starts at the model's reference configuration (all joints 0), at rest, no torque. Throws
  // ModelError, or std::invalid_argument if substeps < 1.
  Robot(const std::string& mjcf_path, const PlantParameters& plant, int substeps = 1);

  Robot(Robot&&) noexcept = default;
  Robot& operator=(Robot&&) noexcept = default;
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;
  ~Robot() = default;

  const std::string& path() const { return path_; }
  const PlantParameters& plant() const { return plant_; }
  int substeps() const { return substeps_; }
  double timestep() const { return model_->opt.timestep; }
  double time() const { return data_->time; }

  // Link (load-side) joints j1..j6 and motor rotors (encoder side, motor angle / gear), rad and
  // rad/s.
  robot::Vector6d joint_positions() const;
  robot::Vector6d joint_velocities() const;
  double motor_position(int joint) const;
  double motor_velocity(int joint) const;
  robot::Vector6d motor_positions() const;
  // The arm at rest with its rotors at `q`; on the loaded arm each link hangs on its reducer in
  // static equilibrium (the twist carrying gravity), on the bench the links are at q. Recomputes
  // the derived quantities. Throws std::invalid_argument for a non-finite value.
  void set_joint_positions(const robot::Vector6d& q);

  // The drive's torque on rotor i (joint side, N m), applied from the next step on.
  void set_motor_torque(int joint, double torque_nm);
  double motor_torque(int joint) const;
  // The inertia the drive of axis i sees at low frequency at the reference pose: rotor x gear^2
  // plus, on the loaded arm, the link side (mj_fullM); its load inertia setting, kg m^2.
  double drive_inertia(int joint) const { return drive_inertia_[checked_joint(joint)]; }
  // The motor's holding brake (power stage off), and a jam of the whole axis (fault injection:
  // rotor and link held for good, the drive cannot follow and trips on following error). Both
  // hold a joint by a very large damping, which the Euler integrator treats implicitly.
  void set_brake(int joint, bool engaged);
  void set_jammed(int joint);

  // One physics step of kControlPeriod / substeps. Throws PhysicsDiverged if MuJoCo warns of an
  // unstable state (bad accelerations, velocities or positions). Allocation-free.
  void substep();
  // substeps() calls of substep(), then the kinematics of the final state, so that tcp_* describe
  // the state the cycle ended in: one cycle with the torques held. (The harness reads joint
  // positions only and skips that: each mj_step computes the kinematics of its own start.)
  void step();

  // The tool-centre site "tcp" in the world (= DH base) frame, millimetres, link side.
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
  int id_of(mjtObj type, const std::string& name) const;
  void apply_plant();
  void update_held_damping(int joint);
  void links_follow_rotors();  // the paper's bench

  std::string path_;
  PlantParameters plant_;
  int substeps_ = 1;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::array<int, kJoints> link_qpos_{}, link_dof_{}, motor_qpos_{}, motor_dof_{}, actuator_{};
  std::array<int, kJoints> tendon_{};
  std::array<double, kJoints> drive_inertia_{};
  std::array<bool, kJoints> braked_{}, jammed_{};
  int tcp_site_ = -1;
  int payload_body_ = -1;
};

}  // namespace mrtsltp::sim
