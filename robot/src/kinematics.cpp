// Forward and analytic inverse kinematics for modified-DH robots with a spherical wrist
// (the paper's section 4.3, table 1). See kinematics.hpp for the conventions.
#include "mrtsltp/robot/kinematics.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace mrtsltp::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

double rad(double deg) { return deg * kPi / 180.0; }
double deg(double r) { return r * 180.0 / kPi; }

// sin/cos of multiples of 90 degrees exactly, so that table entries such as alpha = -90 give exact
// zeros and ones (the MJCF frames are written from the same exact values).
void exact_sin_cos(double angle_deg, double& s, double& c) {
  const double quarter = angle_deg / 90.0;
  if (quarter == std::round(quarter)) {
    const long k = ((static_cast<long>(std::round(quarter)) % 4) + 4) % 4;
    static constexpr double kSin[4] = {0.0, 1.0, 0.0, -1.0};
    static constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0};
    s = kSin[k];
    c = kCos[k];
    return;
  }
  s = std::sin(rad(angle_deg));
  c = std::cos(rad(angle_deg));
}

std::string vector_text(const Vector6d& q) {
  std::ostringstream os;
  os << std::setprecision(10) << "q = [";
  for (int i = 0; i < 6; ++i) os << (i ? ", " : "") << q(i);
  os << "] rad";
  return os.str();
}

bool all_finite(const Eigen::Isometry3d& pose) { return pose.matrix().allFinite(); }

// The joint values equivalent to q modulo 2 pi that lie in [lo - tol, hi + tol], ascending.
void in_range_equivalents(double q, double lo, double hi, double tol, std::vector<double>& out) {
  out.clear();
  for (double v = q + kTwoPi * std::ceil((lo - tol - q) / kTwoPi); v <= hi + tol; v += kTwoPi) {
    out.push_back(v);
  }
}

// Wrapped to (-pi, pi].
double wrap(double a) {
  a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

}  // namespace

const RobotDescription& paper_robot() {
  // Table 1: a_{i-1} (mm), alpha_{i-1} (deg), theta_i offset (deg), d_i (mm), angle range (deg).
  static const RobotDescription robot{"MRTSLTP paper, section 4.3, table 1",
                                      {{{0.0, 0.0, 0.0, 0.0},
                                        {85.0, -90.0, -90.0, 0.0},
                                        {380.0, 0.0, 0.0, 0.0},
                                        {85.0, -90.0, 0.0, 425.0},
                                        {0.0, 90.0, 0.0, 0.0},
                                        {0.0, -90.0, 0.0, 0.0}}},
                                      {{{-170.0, 170.0},
                                        {-92.0, 135.0},
                                        {-129.0, 116.0},
                                        {-160.0, 160.0},
                                        {-120.0, 120.0},
                                        {-360.0, 360.0}}},
                                      {0.0, 0.0, 0.0, 85.0}};
  return robot;
}

Eigen::Isometry3d dh_transform(const DhRow& row, double q_rad) {
  double sa = 0.0;
  double ca = 1.0;
  exact_sin_cos(row.alpha_deg, sa, ca);
  const double theta = q_rad + rad(row.theta_offset_deg);
  const double st = std::sin(theta);
  const double ct = std::cos(theta);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // RotX(alpha) * TransX(a) * RotZ(theta) * TransZ(d), multiplied out (Craig, eq. 3.6).
  t.linear() << ct, -st, 0.0,  //
      st * ca, ct * ca, -sa,   //
      st * sa, ct * sa, ca;
  t.translation() << row.a_mm, -sa * row.d_mm, ca * row.d_mm;
  return t;
}

std::array<Eigen::Isometry3d, 7> forward_frames(const RobotDescription& robot, const Vector6d& q) {
  if (!q.allFinite()) {
    throw KinematicsError("forward kinematics: " + vector_text(q) + " has a non-finite entry");
  }
  std::array<Eigen::Isometry3d, 7> frames;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    t = t * dh_transform(robot.joints[i], q(i));
    frames[i] = t;
  }
  frames[6] = t * dh_transform(robot.tool, 0.0);
  return frames;
}

Eigen::Isometry3d forward_kinematics(const RobotDescription& robot, const Vector6d& q) {
  return forward_frames(robot, q)[6];
}

bool in_range(const RobotDescription& robot, const Vector6d& q, double tolerance_rad) {
  for (int i = 0; i < 6; ++i) {
    if (!(q(i) >= rad(robot.ranges[i].min_deg) - tolerance_rad &&
          q(i) <= rad(robot.ranges[i].max_deg) + tolerance_rad)) {
      return false;
    }
  }
  return true;
}

void check_in_range(const RobotDescription& robot, const Vector6d& q) {
  for (int i = 0; i < 6; ++i) {
    const JointRange& r = robot.ranges[i];
    if (!std::isfinite(q(i))) {
      throw KinematicsError(vector_text(q) + ": q" + std::to_string(i + 1) + " is not finite");
    }
    if (q(i) < rad(r.min_deg) - 1e-9 || q(i) > rad(r.max_deg) + 1e-9) {
      std::ostringstream os;
      os << std::setprecision(10) << vector_text(q) << ": q" << i + 1 << " = " << q(i) << " rad ("
         << deg(q(i)) << " deg) is outside its range [" << r.min_deg << ", " << r.max_deg
         << "] deg";
      throw KinematicsError(os.str());
    }
  }
}

void check_solvable(const RobotDescription& robot) {
  static constexpr double kAlpha[6] = {0.0, -90.0, 0.0, -90.0, 90.0, -90.0};
  const auto& j = robot.joints;
  std::string why;
  for (int i = 0; i < 6 && why.empty(); ++i) {
    if (j[i].alpha_deg != kAlpha[i]) {
      why = "alpha_" + std::to_string(i) + " must be " +
            std::to_string(static_cast<int>(kAlpha[i])) + " deg";
    }
  }
  if (why.empty() && (j[0].a_mm != 0.0 || j[4].a_mm != 0.0 || j[5].a_mm != 0.0)) {
    why = "a_0, a_4 and a_5 must be 0 (the wrist axes must intersect)";
  }
  if (why.empty() && j[4].d_mm != 0.0) why = "d_5 must be 0 (the wrist axes must intersect)";
  if (why.empty() && (j[2].a_mm == 0.0 || std::hypot(j[3].a_mm, j[3].d_mm) == 0.0)) {
    why = "a_2 and the forearm (a_3, d_4) must not be zero";
  }
  for (int i = 0; i < 6 && why.empty(); ++i) {
    if (!(robot.ranges[i].min_deg <= robot.ranges[i].max_deg)) {
      why = "the range of joint " + std::to_string(i + 1) + " is empty";
    }
  }
  if (!why.empty()) {
    throw std::invalid_argument("robot '" + robot.name +
                                "': no analytic inverse kinematics for this DH table: " + why);
  }
}

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  if (!m.allFinite()) throw KinematicsError("rotation matrix has a non-finite entry");
  const double det = m.determinant();
  if (!(det > 1e-9 * std::pow(std::max(1.0, m.cwiseAbs().maxCoeff()), 3))) {
    throw KinematicsError(
        "rotation matrix is singular or a reflection (det = " + std::to_string(det) + ")");
  }
  // Newton's iteration for the orthogonal polar factor, X <- (X + X^-T) / 2: it converges
  // quadratically to the rotation nearest in the Frobenius norm, from any matrix with det > 0.
  Eigen::Matrix3d x = m;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Matrix3d next = 0.5 * (x + x.inverse().transpose());
    const double change = (next - x).cwiseAbs().maxCoeff();
    x = next;
    if (change < 1e-14) break;
  }
  return x;
}

std::string describe_pose(const Eigen::Isometry3d& pose) {
  std::ostringstream os;
  os << std::setprecision(8);
  const auto& p = pose.translation();
  const auto& r = pose.linear();
  os << "p = [" << p(0) << ", " << p(1) << ", " << p(2) << "] mm, R = [";
  for (int i = 0; i < 3; ++i) {
    os << (i ? ", [" : "[") << r(i, 0) << ", " << r(i, 1) << ", " << r(i, 2) << "]";
  }
  os << "]";
  return os.str();
}

namespace {

// theta_1..theta_6 of one geometric solution (no ranges applied yet).
using Thetas = std::array<double, 6>;

// Steps 2 and 3 of the inverse (docs/robot-model.md): the arm's joints place the wrist centre
// `wc`. In frame 1 the wrist centre is (a_1 + u, e, -v) with e = d_2 + d_3 and, in the plane of the
// arm, (u, v) = RotZ(theta_2) [(a_2, 0) + RotZ(theta_3) (a_3, d_4)]: two shoulder branches
// (x_1 = +-sqrt(r^2 - e^2)) and two elbow branches (law of cosines). Appends theta_1..3 of each
// reachable branch; `failure` says why a branch is out of reach.
void solve_arm(const RobotDescription& robot, const Eigen::Vector3d& wc, double theta1_hint,
               std::vector<Thetas>& out, std::string& failure) {
  const auto& j = robot.joints;
  const double e = j[1].d_mm + j[2].d_mm;
  const double a1 = j[1].a_mm;
  const double a2 = j[2].a_mm;
  const double l3 = std::hypot(j[3].a_mm, j[3].d_mm);
  const double phi = std::atan2(j[3].d_mm, j[3].a_mm);
  const double r2 = wc.x() * wc.x() + wc.y() * wc.y();
  const double v = j[0].d_mm - wc.z();
  const double scale = std::max({1.0, std::abs(a1), std::abs(a2), l3, std::abs(e)});
  std::ostringstream why;
  why << "the wrist centre [" << wc.x() << ", " << wc.y() << ", " << wc.z() << "] mm ";
  if (r2 - e * e < -1e-12 * scale * scale) {
    why << "is closer to the axis of joint 1 than the shoulder offset " << std::abs(e) << " mm";
    failure = why.str();
    return;
  }
  const double x1_abs = std::sqrt(std::max(0.0, r2 - e * e));
  // On axis 1 (r = 0, hence e = 0) theta_1 is free: the hint fixes it.
  const bool on_axis = std::sqrt(r2) < 1e-9 * scale;
  // Both shoulder branches coincide when x1 = 0; both elbow branches when the arm is stretched.
  const int shoulder_branches = x1_abs > 0.0 ? 2 : 1;
  for (int sb = 0; sb < shoulder_branches; ++sb) {
    const double x1 = sb == 0 ? x1_abs : -x1_abs;
    const double theta1 = on_axis ? theta1_hint : std::atan2(wc.y(), wc.x()) - std::atan2(e, x1);
    const double u = x1 - a1;
    const double c_beta = (u * u + v * v - a2 * a2 - l3 * l3) / (2.0 * a2 * l3);
    if (std::abs(c_beta) > 1.0 + 1e-12) {
      if (failure.empty()) {
        why << "is " << std::hypot(u, v) << " mm from the shoulder (joint 2) for the "
            << (sb == 0 ? "front" : "back") << " shoulder branch; the arm reaches ["
            << std::abs(std::abs(a2) - l3) << ", " << std::abs(a2) + l3 << "] mm";
        failure = why.str();
      }
      continue;
    }
    const double beta0 = std::acos(std::clamp(c_beta, -1.0, 1.0));
    const int elbow_branches = beta0 > 0.0 ? 2 : 1;
    for (int eb = 0; eb < elbow_branches; ++eb) {
      const double beta = eb == 0 ? beta0 : -beta0;  // beta = theta_3 + phi
      Thetas t{};
      t[0] = theta1;
      t[1] = std::atan2(v, u) - std::atan2(l3 * std::sin(beta), a2 + l3 * std::cos(beta));
      t[2] = beta - phi;
      out.push_back(t);
    }
  }
}

// Step 3 of the inverse: the wrist's joints give the flange orientation. With the alphas -90, 90,
// -90 of joints 4..6, R_36 = RotY(theta_4) RotZ(theta_5) RotY(theta_6) RotX(-90 deg), so
// N = R_36 RotX(90 deg) is a Y-Z-Y Euler product with two branches (theta_5 and -theta_5). Appends
// `arm` completed with each.
void solve_wrist(const Eigen::Matrix3d& r36, const Thetas& arm, double theta4_hint,
                 std::vector<Thetas>& out) {
  Eigen::Matrix3d rx90;
  rx90 << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Matrix3d n = r36 * rx90;
  // sin(theta_5) from the off-diagonal entries, accurate near 0 where sqrt(1 - c^2) is not.
  const double c5 = n(1, 1);
  const double s5 = std::hypot(n(0, 1), n(2, 1));
  const int branches = s5 > 1e-12 ? 2 : 1;
  for (int b = 0; b < branches; ++b) {
    const double sign = b == 0 ? 1.0 : -1.0;
    Thetas t = arm;
    t[4] = std::atan2(sign * s5, c5);
    // Axes 4 and 6 aligned (s5 = 0): only theta_4 +- theta_6 is determined; theta_4 keeps the hint.
    t[3] = branches == 2 ? std::atan2(sign * n(2, 1), -sign * n(0, 1)) : theta4_hint;
    // theta_6 from what remains, RotY(theta_6) = RotZ(theta_5)^T RotY(theta_4)^T N, so that the
    // pose is reproduced to rounding even where theta_4 is ill-conditioned (s5 small).
    const Eigen::Matrix3d rest = (Eigen::AngleAxisd(t[3], Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(t[4], Eigen::Vector3d::UnitZ()))
                                     .toRotationMatrix()
                                     .transpose() *
                                 n;
    t[5] = std::atan2(rest(0, 2), rest(0, 0));
    out.push_back(t);
  }
}

// Step 4: the joint values of one geometric solution at every 2 pi equivalent inside the ranges
// (all combinations), appended unless already present; none, with the first violation in
// `failure`, when some joint has no value in range.
void append_in_range(const RobotDescription& robot, const Thetas& theta,
                     std::vector<Vector6d>& solutions, std::string& failure) {
  std::array<std::vector<double>, 6> choices;
  for (int i = 0; i < 6; ++i) {
    const double q = wrap(theta[i] - rad(robot.joints[i].theta_offset_deg));
    in_range_equivalents(q, rad(robot.ranges[i].min_deg), rad(robot.ranges[i].max_deg), 1e-9,
                         choices[i]);
    if (choices[i].empty()) {
      if (failure.empty()) {
        std::ostringstream os;
        os << std::setprecision(6) << "q" << i + 1 << " = " << deg(q) << " deg outside ["
           << robot.ranges[i].min_deg << ", " << robot.ranges[i].max_deg << "] deg";
        failure = os.str();
      }
      return;
    }
  }
  std::array<std::size_t, 6> k{};
  while (true) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) q(i) = choices[i][k[i]];
    const bool duplicate = std::any_of(solutions.begin(), solutions.end(), [&](const Vector6d& s) {
      return (s - q).cwiseAbs().maxCoeff() < 1e-9;
    });
    if (!duplicate) solutions.push_back(q);
    int i = 5;
    while (i >= 0 && ++k[i] == choices[i].size()) k[i--] = 0;
    if (i < 0) return;
  }
}

}  // namespace

std::vector<Vector6d> inverse_kinematics(const RobotDescription& robot,
                                         const Eigen::Isometry3d& tool_pose, const Vector6d& hint) {
  check_solvable(robot);
  const auto fail = [&](const std::string& why) {
    return KinematicsError("inverse kinematics of " + describe_pose(tool_pose) + ": " + why);
  };
  if (!all_finite(tool_pose)) throw fail("the pose has a non-finite entry");
  if (!hint.allFinite()) throw fail("the hint " + vector_text(hint) + " has a non-finite entry");
  const Eigen::Matrix3d r_in = tool_pose.linear();
  const double ortho_error =
      (r_in.transpose() * r_in - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (ortho_error > 1e-6 || r_in.determinant() < 0.0) {
    std::ostringstream os;
    os << "the rotation is not a proper orthonormal matrix (max |R^T R - I| = " << ortho_error
       << ", det = " << r_in.determinant() << ")";
    throw fail(os.str());
  }
  Eigen::Isometry3d target = tool_pose;
  target.linear() = nearest_rotation(r_in);
  const auto& j = robot.joints;

  // Step 1: the flange (frame 6) from the tool, then the wrist centre: the origin of frames 4 and
  // 5, d_6 behind frame 6 along z_6.
  const Eigen::Isometry3d flange = target * dh_transform(robot.tool, 0.0).inverse();
  const Eigen::Vector3d wc = flange.translation() - j[5].d_mm * flange.linear().col(2);

  std::vector<Thetas> arms;
  std::string reach_failure;
  solve_arm(robot, wc, hint(0) + rad(j[0].theta_offset_deg), arms, reach_failure);
  if (arms.empty()) throw fail("out of reach: " + reach_failure);

  std::vector<Thetas> geometric;
  for (const Thetas& arm : arms) {
    Eigen::Matrix3d r03 = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i)
      r03 = r03 * dh_transform(j[i], arm[i] - rad(j[i].theta_offset_deg)).linear();
    solve_wrist(r03.transpose() * flange.linear(), arm, hint(3) + rad(j[3].theta_offset_deg),
                geometric);
  }

  std::vector<Vector6d> solutions;
  std::string range_failure;
  for (const Thetas& theta : geometric) append_in_range(robot, theta, solutions, range_failure);
  if (solutions.empty()) {
    throw fail("reachable, but every one of the " + std::to_string(geometric.size()) +
               " geometric solutions violates a joint range of the robot (first: " + range_failure +
               ")");
  }
  return solutions;
}

const Vector6d& nearest_solution(const std::vector<Vector6d>& solutions, const Vector6d& previous) {
  if (solutions.empty())
    throw std::invalid_argument("nearest_solution: no solutions to choose from");
  std::size_t best = 0;
  double best_d = (solutions[0] - previous).squaredNorm();
  for (std::size_t i = 1; i < solutions.size(); ++i) {
    const double d = (solutions[i] - previous).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return solutions[best];
}

Vector6d solve_continuous(const RobotDescription& robot, const Eigen::Isometry3d& tool_pose,
                          const Vector6d& previous, double max_step_rad) {
  const Vector6d q = nearest_solution(inverse_kinematics(robot, tool_pose, previous), previous);
  Eigen::Index joint = 0;
  const double step = (q - previous).cwiseAbs().maxCoeff(&joint);
  if (step > max_step_rad) {
    std::ostringstream os;
    os << std::setprecision(6) << "inverse kinematics of " << describe_pose(tool_pose)
       << ": the nearest in-range solution moves q" << joint + 1 << " by " << step
       << " rad from the previous configuration (more than " << max_step_rad
       << " rad): the branch of the path ends here (joint range or singularity)";
    throw KinematicsError(os.str());
  }
  return q;
}

}  // namespace mrtsltp::robot
