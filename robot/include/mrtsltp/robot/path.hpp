// Task-space paths and their rough interpolation into the planner's input: the joint positions Q
// of the paper's sections 4.3 and 5.2 ("the target path is rough interpolated, and the positions in
// joint space are obtained by inverse kinematics of the interpolation points").
//
// Pipeline: TaskPath (geometry, parametrised by arc length s in mm) + SpeedProfile (s(t)) ->
// sample_path (poses every rough-interpolation period) -> to_joint_path (IK with the continuity
// chooser) -> planner::Waypoints (Q, one Eigen::VectorXd of radians per rough-interpolation
// point, with its time).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "mrtsltp/planner/waypoints.hpp"
#include "mrtsltp/robot/kinematics.hpp"

namespace mrtsltp::robot {

// A line or a circular arc in task space with an orientation along it. Positions in mm.
class TaskPath {
 public:
  // Straight line from start to end; the orientation is slerped from start's to end's.
  // Throws std::invalid_argument for non-finite input or coincident end points.
  static TaskPath line(const Eigen::Isometry3d& start, const Eigen::Isometry3d& end);

  // The arc of the circle through the three positions that starts at start, passes middle and
  // ends at end. The orientation is slerped start -> middle -> end (middle reached where the arc
  // passes the middle position) when through_middle_orientation, else start -> end over the whole
  // arc. Throws std::invalid_argument for non-finite input, coincident or collinear points.
  static TaskPath arc(const Eigen::Isometry3d& start, const Eigen::Isometry3d& middle,
                      const Eigen::Isometry3d& end, bool through_middle_orientation = true);

  double length_mm() const { return length_; }
  bool is_arc() const { return is_arc_; }
  // s is clamped to [0, length_mm()].
  Eigen::Vector3d position(double s_mm) const;
  Eigen::Quaterniond orientation(double s_mm) const;
  Eigen::Isometry3d pose(double s_mm) const;

 private:
  TaskPath() = default;

  bool is_arc_ = false;
  double length_ = 0.0;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_ = Eigen::Vector3d::Zero();
  // Arc: p(phi) = centre + radius (cos(phi) u + sin(phi) v), phi in [0, sweep].
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v_ = Eigen::Vector3d::UnitY();
  double radius_ = 0.0;
  // Orientation key frames at arc lengths knots_ (two or three of them).
  std::vector<double> knots_;
  std::vector<Eigen::Quaterniond> keys_;
};

// Arc length along a path as a function of time, starting and ending at rest (except `constant`),
// built of phases of constant jerk. Units: mm, s.
class SpeedProfile {
 public:
  // Constant speed over the whole length, no acceleration phases: the paper's section 5.2 feeds
  // the path at its "generalized velocity" and leaves acceleration to the planner.
  static SpeedProfile constant(double length_mm, double speed_mm_s);
  // Trapezoidal velocity: accelerate at a_max to v_max (or less on a short path), cruise, brake.
  static SpeedProfile trapezoidal(double length_mm, double v_max, double a_max);
  // S-type (seven phases, jerk-limited): |v| <= v_max, |a| <= a_max, |jerk| <= j_max, with the
  // cruise speed and acceleration reduced on short paths so that the profile is time-optimal.
  static SpeedProfile s_type(double length_mm, double v_max, double a_max, double j_max);
  // S-type of a prescribed duration: acceleration and deceleration each take accel_fraction of it
  // (< 0.5), and the jerk phases jerk_fraction of each of those (<= 0.5).
  static SpeedProfile s_type_with_duration(double length_mm, double duration_s,
                                           double accel_fraction, double jerk_fraction);

  double length_mm() const { return length_; }
  double duration_s() const { return duration_; }
  double peak_velocity() const { return peak_v_; }
  double peak_acceleration() const { return peak_a_; }
  // Arc length, speed, acceleration at time t (clamped to [0, duration]).
  double position(double t) const;
  double velocity(double t) const;
  double acceleration(double t) const;

 private:
  struct Spec {  // a phase as built: its duration, the acceleration it starts with, its jerk
    double duration, a0, jerk;
  };
  struct Phase {  // a phase as evaluated, with the state at its start
    double t0, duration, s0, v0, a0, jerk;
  };
  SpeedProfile(double length, double v0, double peak_v, double peak_a,
               const std::vector<Spec>& specs);
  const Phase& phase_at(double t) const;

  double length_ = 0.0;
  double duration_ = 0.0;
  double peak_v_ = 0.0;
  double peak_a_ = 0.0;
  std::vector<Phase> phases_;
};

// Poses along a path every `period_s`: t_k = k * period for as long as the profile lasts, plus the
// end of the path at t = duration when the duration is not a whole number of periods.
struct TaskSamples {
  std::vector<double> times_s;
  std::vector<double> arc_length_mm;
  std::vector<Eigen::Isometry3d> poses;
};
TaskSamples sample_path(const TaskPath& path, const SpeedProfile& profile, double period_s);

// A joint jump between consecutive samples larger than this is a change of IK branch, not motion:
// the paper's paths move a joint by at most a few hundredths of a radian per 2 ms sample, and a
// change of branch moves some joint by far more (a wrist flip moves q4 and q6 by pi).
constexpr double kDefaultMaxJointStep = 0.35;

// Converts task samples to joint positions with the continuity chooser (solve_continuous). The
// first sample's in-range solutions are tried in order of distance from `seed`; the first whose
// whole path stays in range without a step above max_step_rad is returned. Throws KinematicsError
// naming the sample (index, time, pose) where the last candidate failed.
planner::Waypoints to_joint_path(const RobotDescription& robot, const TaskSamples& samples,
                                 const Vector6d& seed = Vector6d::Zero(),
                                 double max_step_rad = kDefaultMaxJointStep);

// The paper's cases, ready to plan (robot: paper_robot(), seed: the zero configuration).
struct PaperCase {
  std::string name;
  TaskPath path;
  SpeedProfile profile;
  double period_s;
};
// "4.3-arc": section 4.3's arc through the three given poses (slerp through the middle
//   orientation), S-type profile of duration 201 * 2 ms = 0.402 s so that 202 samples at 2 ms span
//   it exactly; acceleration and deceleration a third of the time each, jerk phases a third of
//   those (the paper gives no speed, only the point count and period).
// "5.2-line": line [93.59, 214, -63.34] -> [98.09, 55.47, -537.7] mm, constant 1.25 m/s, 2 ms.
// "5.2-arc": arc [98.09, 55.47, -537.7] -> [161.6, 3.531, -407.3] -> [245.8, 17.6, -270.1] mm,
//   constant 0.8 m/s, 2 ms.
// "5.2-line-slow", "5.2-arc-slow": the same points with a 10 ms period, i.e. five times slower.
// Section 5.2's orientation R is fixed along both paths. The paper's matrices are rounded to 3 or 4
// decimals; they are projected onto the nearest rotation (nearest_rotation).
std::vector<std::string> paper_case_names();
// Throws std::invalid_argument naming the unknown case and the known ones.
PaperCase paper_case(const std::string& name);
// sample_path + to_joint_path for a paper case on paper_robot().
planner::Waypoints paper_joint_path(const std::string& name);

// Section 5.2's fixed tool orientation, projected onto SO(3).
Eigen::Matrix3d paper_5_2_orientation();

}  // namespace mrtsltp::robot
