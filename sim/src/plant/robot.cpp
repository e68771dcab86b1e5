// Loading and stepping the MuJoCo model of the robot (see robot.hpp).
#include "mrtsltp/sim/plant/robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mrtsltp::sim {
namespace {

void require_finite(const robot::Vector6d& v, const char* what) {
  if (!v.allFinite())
    throw std::invalid_argument(std::string("Robot: ") + what + " has a non-finite entry");
}

}  // namespace

Robot::Robot(const std::string& mjcf_path, int substeps) : path_(mjcf_path), substeps_(substeps) {
  if (substeps < 1) throw std::invalid_argument("Robot: substeps must be >= 1");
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
    const std::string joint = "j" + std::to_string(i + 1);
    const std::string actuator = "act" + std::to_string(i + 1);
    const int j = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    if (j < 0)
      throw ModelError("MJCF model '" + mjcf_path + "' has no joint named '" + joint + "'");
    if (m->jnt_type[j] != mjJNT_HINGE) {
      throw ModelError("MJCF model '" + mjcf_path + "': joint '" + joint + "' is not a hinge");
    }
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, actuator.c_str());
    if (a < 0) {
      throw ModelError("MJCF model '" + mjcf_path + "' has no actuator named '" + actuator + "'");
    }
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) {
      throw ModelError("MJCF model '" + mjcf_path + "': actuator '" + actuator +
                       "' does not drive joint '" + joint + "'");
    }
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    actuator_[i] = a;
    model_damping_[i] = m->dof_damping[m->jnt_dofadr[j]];
    model_force_limit_[i] =
        m->actuator_forcelimited[a]
            ? std::min(-m->actuator_forcerange[2 * a], m->actuator_forcerange[2 * a + 1])
            : std::numeric_limits<double>::infinity();
  }
  tcp_site_ = mj_name2id(m, mjOBJ_SITE, "tcp");
  if (tcp_site_ < 0) throw ModelError("MJCF model '" + mjcf_path + "' has no site named 'tcp'");
  model_->opt.timestep = kControlPeriod / substeps_;
  mj_forward(model_.get(), data_.get());
}

void Robot::set_feedforward_torque(int joint, double torque_nm) {
  data_->qfrc_applied[dof_adr_[checked_joint(joint)]] = torque_nm;
}

void Robot::set_force_limit(int joint, double limit_nm) {
  const int i = checked_joint(joint);
  const double limit = std::min(std::abs(limit_nm), model_force_limit_[i]);
  const int a = actuator_[i];
  model_->actuator_forcelimited[a] = 1;
  model_->actuator_forcerange[2 * a] = -limit;
  model_->actuator_forcerange[2 * a + 1] = limit;
}

double Robot::force_limit(int joint) const {
  return model_->actuator_forcerange[2 * actuator_[checked_joint(joint)] + 1];
}

void Robot::set_joint_held(int joint, bool held) {
  // 1e7 N m s/rad: the servo's few hundred N m (or gravity) move the joint by well under a
  // microradian per second.
  const int i = checked_joint(joint);
  model_->dof_damping[dof_adr_[i]] = held ? 1e7 : model_damping_[i];
}

robot::Vector6d Robot::joint_positions() const {
  robot::Vector6d q;
  for (int i = 0; i < kJoints; ++i) q(i) = data_->qpos[qpos_adr_[i]];
  return q;
}

robot::Vector6d Robot::joint_velocities() const {
  robot::Vector6d v;
  for (int i = 0; i < kJoints; ++i) v(i) = data_->qvel[dof_adr_[i]];
  return v;
}

void Robot::set_joint_positions(const robot::Vector6d& q) {
  require_finite(q, "joint positions");
  for (int i = 0; i < kJoints; ++i) data_->qpos[qpos_adr_[i]] = q(i);
  mj_forward(model_.get(), data_.get());
}

void Robot::set_joint_velocities(const robot::Vector6d& qdot) {
  require_finite(qdot, "joint velocities");
  for (int i = 0; i < kJoints; ++i) data_->qvel[dof_adr_[i]] = qdot(i);
  mj_forward(model_.get(), data_.get());
}

void Robot::set_ctrl(const robot::Vector6d& ctrl) {
  require_finite(ctrl, "ctrl");
  for (int i = 0; i < kJoints; ++i) data_->ctrl[actuator_[i]] = ctrl(i);
}

robot::Vector6d Robot::ctrl() const {
  robot::Vector6d c;
  for (int i = 0; i < kJoints; ++i) c(i) = data_->ctrl[actuator_[i]];
  return c;
}

robot::Vector6d Robot::actuator_forces() const {
  robot::Vector6d f;
  for (int i = 0; i < kJoints; ++i) f(i) = data_->actuator_force[actuator_[i]];
  return f;
}

int Robot::checked_joint(int joint) const {
  if (joint < 0 || joint >= kJoints) {
    throw std::invalid_argument("Robot: joint index " + std::to_string(joint) + " is not in 0..5");
  }
  const int a = actuator_[joint];
  if (model_->actuator_gaintype[a] != mjGAIN_FIXED ||
      model_->actuator_biastype[a] != mjBIAS_AFFINE) {
    throw ModelError("MJCF model '" + path_ + "': actuator act" + std::to_string(joint + 1) +
                     " is not an affine position servo (gaintype fixed, biastype affine)");
  }
  return a;
}

void Robot::set_servo_gains(int joint, double kp, double kv) {
  const int a = checked_joint(joint);
  if (!(std::isfinite(kp) && std::isfinite(kv) && kp >= 0.0 && kv >= 0.0)) {
    throw std::invalid_argument("Robot: servo gains must be finite and >= 0");
  }
  // force = gain * ctrl + bias0 + bias1 * q + bias2 * qdot (MuJoCo's affine actuator).
  model_->actuator_gainprm[a * mjNGAIN + 0] = kp;
  model_->actuator_biasprm[a * mjNBIAS + 0] = 0.0;
  model_->actuator_biasprm[a * mjNBIAS + 1] = -kp;
  model_->actuator_biasprm[a * mjNBIAS + 2] = -kv;
}

double Robot::servo_kp(int joint) const {
  return model_->actuator_gainprm[checked_joint(joint) * mjNGAIN];
}

double Robot::servo_kv(int joint) const {
  return -model_->actuator_biasprm[checked_joint(joint) * mjNBIAS + 2];
}

void Robot::step() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const int bad_before = d->warning[mjWARN_BADQACC].number;
  for (int i = 0; i < substeps_; ++i) mj_step(m, d);
  mj_kinematics(m, d);
  // MuJoCo resets the state silently when the accelerations blow up; that must not pass unseen.
  if (d->warning[mjWARN_BADQACC].number != bad_before) {
    throw std::runtime_error("simulation of '" + path_ +
                             "' diverged (bad accelerations) near t = " + std::to_string(d->time) +
                             " s");
  }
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
