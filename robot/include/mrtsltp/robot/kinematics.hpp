// Kinematics of a 6-axis serial robot described by a modified (Craig) DH table, and the paper's
// robot (section 4.3, table 1, Fig. 15). Positions are in millimetres, joint values in radians;
// the table itself is kept in the paper's units (millimetres and degrees) so it reads like table 1.
//
// Conventions (shared with models/robot6.xml, see docs/robot-model.md):
// - Link transform i-1 -> i: T = RotX(alpha_{i-1}) * TransX(a_{i-1}) * RotZ(theta_i) * TransZ(d_i),
//   with theta_i = q_i + theta_offset_i. Table 1's theta column gives the offsets: -90 deg for
//   joint 2, 0 for the others.
// - The joint ranges of table 1 apply to the joint values q_i (what the drives command), not to
//   theta_i.
// - Table 1's row i = 7 is the tool: a fixed DH row from frame 6 to the tool centre (d = 85 mm).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrtsltp::robot {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// One row of a modified DH table, in the paper's units.
struct DhRow {
  double a_mm = 0.0;              // a_{i-1}: distance along x_{i-1}
  double alpha_deg = 0.0;         // alpha_{i-1}: twist about x_{i-1}
  double theta_offset_deg = 0.0;  // theta_i - q_i
  double d_mm = 0.0;              // d_i: distance along z_i
};

struct JointRange {
  double min_deg = 0.0;
  double max_deg = 0.0;
};

// A robot as data: six revolute joints, their ranges and the tool row.
struct RobotDescription {
  std::string name;
  std::array<DhRow, 6> joints;
  std::array<JointRange, 6> ranges;
  DhRow tool;  // fixed transform from frame 6 to the tool frame (its theta_offset is the angle)
};

// Table 1 of the paper.
const RobotDescription& paper_robot();

// Unreachable poses, configurations outside the joint ranges, non-finite input, discontinuities.
// The message names the pose or configuration and the reason.
class KinematicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Homogeneous transform of one DH row for joint value q (radians), translation in mm.
Eigen::Isometry3d dh_transform(const DhRow& row, double q_rad);

// Frames 1..6 and the tool frame (index 6) in the base frame, mm. Throws KinematicsError if q has a
// non-finite entry. Does not check the ranges, so that measured positions slightly past a limit can
// still be mapped to task space.
std::array<Eigen::Isometry3d, 7> forward_frames(const RobotDescription& robot, const Vector6d& q);

// The tool frame in the base frame (mm): forward_frames(robot, q)[6].
Eigen::Isometry3d forward_kinematics(const RobotDescription& robot, const Vector6d& q);

// True when every q_i lies in its range (within tolerance_rad).
bool in_range(const RobotDescription& robot, const Vector6d& q, double tolerance_rad = 1e-9);

// Throws KinematicsError naming the first joint outside its range (or non-finite).
void check_in_range(const RobotDescription& robot, const Vector6d& q);

// Throws std::invalid_argument unless the table has the structure the analytic inverse solves:
// alpha = 0, -90, 0, -90, 90, -90 deg; a_0 = a_4 = a_5 = 0; d_5 = 0 (a spherical wrist whose centre
// is the origin of frame 4); a_2 and the forearm (a_3, d_4) not zero. d_1, the shoulder offset
// d_2 + d_3, d_6, the offsets, the ranges and the tool are free. Table 1 has this structure.
void check_solvable(const RobotDescription& robot);

// Every configuration within the joint ranges whose tool frame is `tool_pose` (mm): up to two
// shoulder, two elbow and two wrist branches, each joint also at q +- 2 pi where the range allows
// (table 1's joint 6 spans +-360 deg, so most poses have two q6). The order is deterministic but
// carries no meaning; use nearest_solution to choose.
// At a singularity the solution set is a continuum; one member is returned, fixing the free angle
// from `hint`: q1 = hint(0) when the wrist centre is on the axis of joint 1, q4 = hint(3) when
// sin(theta_5) = 0 (axes 4 and 6 aligned).
// The rotation must be orthonormal to 1e-6 (it is projected onto SO(3) before solving; use
// nearest_rotation for rounded data). Throws KinematicsError for a non-finite or non-orthonormal
// pose, a pose out of reach, or one whose solutions all violate a joint range; the message names
// the pose and the reason.
std::vector<Vector6d> inverse_kinematics(const RobotDescription& robot,
                                         const Eigen::Isometry3d& tool_pose,
                                         const Vector6d& hint = Vector6d::Zero());

// The solution nearest to `previous` (Euclidean distance in joint space, first one on a tie).
// Throws std::invalid_argument when `solutions` is empty.
const Vector6d& nearest_solution(const std::vector<Vector6d>& solutions, const Vector6d& previous);

// The continuity chooser for a path: the in-range solution of `tool_pose` nearest to `previous`,
// with `previous` as the hint at singularities. A path that is continuous in task space and stays
// on one branch moves every joint by a small amount per sample; when the nearest solution moves
// some joint by more than max_step_rad, the branch has ended (range limit or loss of reach) and the
// only ways on are jumps, so this throws KinematicsError naming the pose, the joint and the step.
Vector6d solve_continuous(const RobotDescription& robot, const Eigen::Isometry3d& tool_pose,
                          const Vector6d& previous, double max_step_rad);

// The rotation nearest to m in the Frobenius norm (polar decomposition), for rounded matrices such
// as the paper's. Throws KinematicsError if m has a non-finite entry or is singular.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);

// Human-readable pose for error messages: "p = [x, y, z] mm, R = [[...], [...], [...]]".
std::string describe_pose(const Eigen::Isometry3d& pose);

}  // namespace mrtsltp::robot
