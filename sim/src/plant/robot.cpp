// Loading the MuJoCo model of the robot, applying the plant parameters, stepping it (see
// robot.hpp).
#include "mrtsltp/sim/plant/robot.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace mrtsltp::sim {
namespace {

// A held joint: 1e7 N m s/rad moves the joint well under a microradian per second under the
// drives' few hundred N m or gravity.
constexpr double kHeldDamping = 1e7;
// The MuJoCo warnings that mean the state is no longer physics (it resets the state, or zeroes a
// bad ctrl, and carries on).
constexpr mjtWarning kDivergence[] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC,
                                      mjWARN_BADCTRL};

// MuJoCo's default warning and error handlers print and append to MUJOCO_LOG.TXT in the working
// folder. Warnings are read from mjData (substep); errors become exceptions.
void ignore_warning(const char*) {}
void throw_error(const char* message) { throw ModelError(std::string("MuJoCo error: ") + message); }
void install_handlers() {
  mju_user_warning = ignore_warning;
  mju_user_error = throw_error;
}

void require_finite(const robot::Vector6d& v, const char* what) {
  if (!v.allFinite())
    throw std::invalid_argument(std::string("Robot: ") + what + " has a non-finite entry");
}

int warnings(const mjData* d) {
  int n = 0;
  for (const mjtWarning w : kDivergence) n += d->warning[w].number;
  return n;
}

}  // namespace

Robot::Robot(const std::string& mjcf_path, const PlantParameters& plant, int substeps)
    : path_(mjcf_path), plant_(plant), substeps_(substeps) {
  if (substeps < 1) throw std::invalid_argument("Robot: substeps must be >= 1");
  install_handlers();
  char error[1000] = "";
  model_.reset(mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof error));
  if (!model_) {
    std::string message = error[0] ? error : "unknown MuJoCo error";
    for (char& c : message) c = c == '\n' ? ' ' : c;  // one line, for logs and exit messages
    throw ModelError("cannot load MJCF model '" + mjcf_path + "': " + message);
  }
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw ModelError("cannot allocate MuJoCo data for '" + mjcf_path + "'");
  const mjModel* m = model_.get();
  for (int i = 0; i < kJoints; ++i) {
    const std::string n = std::to_string(i + 1);
    const int link = id_of(mjOBJ_JOINT, "j" + n), motor = id_of(mjOBJ_JOINT, "m" + n);
    for (const int j : {link, motor}) {
      if (m->jnt_type[j] != mjJNT_HINGE) {
        throw ModelError("MJCF model '" + mjcf_path + "': joint '" +
                         std::string(mj_id2name(m, mjOBJ_JOINT, j)) + "' is not a hinge");
      }
    }
    const int a = id_of(mjOBJ_ACTUATOR, "act" + n);
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != motor ||
        m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_biastype[a] != mjBIAS_NONE) {
      throw ModelError("MJCF model '" + mjcf_path + "': actuator 'act" + n +
                       "' is not a motor (torque) actuator on joint 'm" + n + "'");
    }
    const int t = id_of(mjOBJ_TENDON, "twist" + n);
    link_qpos_[i] = m->jnt_qposadr[link];
    link_dof_[i] = m->jnt_dofadr[link];
    motor_qpos_[i] = m->jnt_qposadr[motor];
    motor_dof_[i] = m->jnt_dofadr[motor];
    actuator_[i] = a;
    tendon_[i] = t;
  }
  tcp_site_ = id_of(mjOBJ_SITE, "tcp");
  payload_body_ = id_of(mjOBJ_BODY, "payload");
  model_->opt.timestep = kControlPeriod / substeps_;
  apply_plant();
  mj_forward(model_.get(), data_.get());
}

int Robot::id_of(mjtObj type, const std::string& name) const {
  const int id = mj_name2id(model_.get(), type, name.c_str());
  if (id < 0) {
    throw ModelError("MJCF model '" + path_ + "' has no " + mju_type2Str(type) + " named '" + name +
                     "'");
  }
  return id;
}

void Robot::apply_plant() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const PlantParameters& p = plant_;
  for (int i = 0; i < kJoints; ++i) {
    // The rotor as the joint sees it: J_rotor N^2; its friction as given at the joint.
    const double ratio = p.gear_ratio[static_cast<std::size_t>(i)];
    m->dof_armature[motor_dof_[i]] =
        p.rotor_inertia_kgm2[static_cast<std::size_t>(i)] * ratio * ratio;
    m->dof_frictionloss[motor_dof_[i]] = p.coulomb_friction_nm[static_cast<std::size_t>(i)];
    m->dof_damping[motor_dof_[i]] = p.viscous_friction_nms_rad[static_cast<std::size_t>(i)];
    m->dof_armature[link_dof_[i]] = 0;
    m->dof_damping[link_dof_[i]] = p.loaded() ? 0.0 : kHeldDamping;  // the bench: no dynamics
    m->dof_frictionloss[link_dof_[i]] = 0;
    m->tendon_stiffness[tendon_[i]] = 0;
    m->tendon_damping[tendon_[i]] = 0;
  }
  // The payload: a solid sphere of radius 50 mm at the tool centre (its inertia 2/5 m r^2).
  const double r = 0.05, mass = p.loaded() ? p.payload_kg : 0.0;
  m->body_mass[payload_body_] = mass;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * payload_body_ + k] = 0.4 * mass * r * r;
  // MuJoCo keeps the inertia of "simple" bodies (rotor 1 hangs from the world) as a constant of
  // the compiled model (dof_M0): recompute the constants for the new armatures and masses.
  mj_setConst(m, d);
  // The drives' load inertia, and the reducer's damping for its damping ratio, at the reference
  // pose: the link side from the joint-space inertia matrix.
  mj_forward(m, d);
  std::vector<mjtNum> full(static_cast<std::size_t>(m->nv) * m->nv);
  mj_fullM(m, full.data(), d->qM);
  for (int i = 0; i < kJoints; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const double rotor = m->dof_armature[motor_dof_[i]];
    if (!p.loaded()) {
      drive_inertia_[a] = rotor;
      continue;
    }
    const double link = full[static_cast<std::size_t>(link_dof_[i]) * m->nv +
                             static_cast<std::size_t>(link_dof_[i])];
    drive_inertia_[a] = rotor + link;
    // The two inertias against each other through the spring: c = 2 zeta sqrt(k mu), with the
    // reduced inertia mu = I_rotor I_link / (I_rotor + I_link).
    const double k = p.joint_stiffness_nm_rad[a], mu = rotor * link / (rotor + link);
    m->tendon_stiffness[tendon_[i]] = k;
    m->tendon_damping[tendon_[i]] = 2 * p.reducer_damping_ratio[a] * std::sqrt(k * mu);
  }
}

void Robot::set_motor_torque(int joint, double torque_nm) {
  data_->ctrl[actuator_[checked_joint(joint)]] = torque_nm;
}

double Robot::motor_torque(int joint) const { return data_->ctrl[actuator_[checked_joint(joint)]]; }

void Robot::update_held_damping(int joint) {
  const auto a = static_cast<std::size_t>(joint);
  const bool held = braked_[a] || jammed_[a];
  model_->dof_damping[motor_dof_[joint]] = held ? kHeldDamping : plant_.viscous_friction_nms_rad[a];
  if (plant_.loaded()) model_->dof_damping[link_dof_[joint]] = jammed_[a] ? kHeldDamping : 0.0;
}

void Robot::set_brake(int joint, bool engaged) {
  braked_[static_cast<std::size_t>(checked_joint(joint))] = engaged;
  update_held_damping(joint);
}

void Robot::set_jammed(int joint) {
  jammed_[static_cast<std::size_t>(checked_joint(joint))] = true;
  update_held_damping(joint);
  // The collision stops the axis at once (and a held joint must not carry a velocity, see
  // links_follow_rotors).
  data_->qvel[motor_dof_[joint]] = 0;
  data_->qvel[link_dof_[joint]] = 0;
}

robot::Vector6d Robot::joint_positions() const {
  robot::Vector6d q;
  for (int i = 0; i < kJoints; ++i) q(i) = data_->qpos[link_qpos_[i]];
  return q;
}

robot::Vector6d Robot::joint_velocities() const {
  robot::Vector6d v;
  for (int i = 0; i < kJoints; ++i) v(i) = data_->qvel[link_dof_[i]];
  return v;
}

double Robot::motor_position(int joint) const {
  return data_->qpos[motor_qpos_[checked_joint(joint)]];
}

double Robot::motor_velocity(int joint) const {
  return data_->qvel[motor_dof_[checked_joint(joint)]];
}

robot::Vector6d Robot::motor_positions() const {
  robot::Vector6d q;
  for (int i = 0; i < kJoints; ++i) q(i) = data_->qpos[motor_qpos_[i]];
  return q;
}

void Robot::set_joint_positions(const robot::Vector6d& q) {
  require_finite(q, "joint positions");
  for (int i = 0; i < kJoints; ++i) {
    data_->qpos[link_qpos_[i]] = q(i);
    data_->qpos[motor_qpos_[i]] = q(i);
  }
  mju_zero(data_->qvel, model_->nv);
  mj_forward(model_.get(), data_.get());
  if (!plant_.loaded()) return;
  // The loaded arm starts in static equilibrium on its reducers, the rotors at q: each link sags
  // by the twist that carries its gravity torque, k (q_motor - q_link) = bias(q_link). A fixed
  // point; the twist is 1e-3 of the stiffness' scale, so a few rounds converge to rounding.
  for (int round = 0; round < 10; ++round) {
    for (int i = 0; i < kJoints; ++i) {
      const double k = plant_.joint_stiffness_nm_rad[static_cast<std::size_t>(i)];
      data_->qpos[link_qpos_[i]] = q(i) - data_->qfrc_bias[link_dof_[i]] / k;
    }
    mj_forward(model_.get(), data_.get());
  }
}

int Robot::checked_joint(int joint) const {
  if (joint < 0 || joint >= kJoints) {
    throw std::invalid_argument("Robot: joint index " + std::to_string(joint) + " is not in 0..5");
  }
  return joint;
}

void Robot::links_follow_rotors() {
  // Positions only: the links are held (a very large damping), and a velocity on a held joint
  // would be an enormous explicit acceleration, which MuJoCo takes for a diverged state.
  for (int i = 0; i < kJoints; ++i) data_->qpos[link_qpos_[i]] = data_->qpos[motor_qpos_[i]];
}

void Robot::substep() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const int before = warnings(d);
  const double t = d->time;  // MuJoCo resets the time too when it resets a diverged state
  mj_step(m, d);
  if (!plant_.loaded()) links_follow_rotors();
  // MuJoCo resets the state silently when it blows up; that must not pass unseen.
  if (warnings(d) != before) {
    throw PhysicsDiverged(
        "physics diverged (MuJoCo: unstable state) at t = " + std::to_string(t) + " s", t);
  }
}

void Robot::step() {
  for (int i = 0; i < substeps_; ++i) substep();
  mj_kinematics(model_.get(), data_.get());
}

Eigen::Vector3d Robot::tcp_position_mm() const {
  return 1000.0 * Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * tcp_site_);
}

Eigen::Isometry3d Robot::tcp_pose_mm() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat +
                                                                              9 * tcp_site_);
  t.translation() = tcp_position_mm();
  return t;
}

}  // namespace mrtsltp::sim
