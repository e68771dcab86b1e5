// Task-space path geometry: lines, circular arcs through three points, and the orientation along
// them by quaternion slerp (the paper's sections 4.3 and 5.2 give paths as start/middle/end poses).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mrtsltp/robot/path.hpp"

namespace mrtsltp::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string point_text(const Eigen::Vector3d& p) {
  std::ostringstream os;
  os << "[" << p.x() << ", " << p.y() << ", " << p.z() << "] mm";
  return os.str();
}

// The orientation of a key pose as a unit quaternion; the rotation must already be orthonormal.
Eigen::Quaterniond key_orientation(const Eigen::Isometry3d& pose, const char* which) {
  if (!pose.matrix().allFinite()) {
    throw std::invalid_argument(std::string("path: the ") + which + " pose has a non-finite entry");
  }
  const Eigen::Matrix3d r = pose.linear();
  const double error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > 1e-6 || r.determinant() < 0.0) {
    throw std::invalid_argument(
        std::string("path: the ") + which +
        " rotation is not orthonormal (use nearest_rotation for rounded data)");
  }
  return Eigen::Quaterniond(r).normalized();
}

}  // namespace

TaskPath TaskPath::line(const Eigen::Isometry3d& start, const Eigen::Isometry3d& end) {
  TaskPath path;
  const Eigen::Quaterniond q0 = key_orientation(start, "start");
  const Eigen::Quaterniond q1 = key_orientation(end, "end");
  path.start_ = start.translation();
  path.end_ = end.translation();
  path.length_ = (path.end_ - path.start_).norm();
  if (!(path.length_ > 1e-9)) {
    throw std::invalid_argument("line path: start and end " + point_text(path.start_) +
                                " coincide (a pure rotation is not a path)");
  }
  path.knots_ = {0.0, path.length_};
  path.keys_ = {q0, q1};
  return path;
}

TaskPath TaskPath::arc(const Eigen::Isometry3d& start, const Eigen::Isometry3d& middle,
                       const Eigen::Isometry3d& end, bool through_middle_orientation) {
  TaskPath path;
  const Eigen::Quaterniond q0 = key_orientation(start, "start");
  const Eigen::Quaterniond qm = key_orientation(middle, "middle");
  const Eigen::Quaterniond q1 = key_orientation(end, "end");
  const Eigen::Vector3d a = start.translation();
  const Eigen::Vector3d b = middle.translation();
  const Eigen::Vector3d c = end.translation();
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const double min_gap = std::min({ab.norm(), ac.norm(), (c - b).norm()});
  if (!(min_gap > 1e-9)) {
    throw std::invalid_argument("arc path: two of the points " + point_text(a) + ", " +
                                point_text(b) + ", " + point_text(c) + " coincide");
  }
  const Eigen::Vector3d n = ab.cross(ac);
  // sin of the angle at the start point; below 1e-9 the circle is a line to rounding.
  if (!(n.norm() > 1e-9 * ab.norm() * ac.norm())) {
    throw std::invalid_argument("arc path: the points " + point_text(a) + ", " + point_text(b) +
                                ", " + point_text(c) + " are collinear, so no circle passes them");
  }
  // Circumcentre of the triangle (a, b, c).
  path.centre_ = a + (ab.squaredNorm() * ac.cross(n) + ac.squaredNorm() * n.cross(ab)) /
                         (2.0 * n.squaredNorm());
  path.radius_ = (a - path.centre_).norm();
  // n = ab x ac orients the circle so that a, b, c follow each other counter-clockwise about n.
  path.u_ = (a - path.centre_) / path.radius_;
  path.v_ = n.normalized().cross(path.u_);
  const auto angle_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d r = p - path.centre_;
    const double phi = std::atan2(r.dot(path.v_), r.dot(path.u_));
    return phi < 0.0 ? phi + 2.0 * kPi : phi;
  };
  const double phi_middle = angle_of(b);
  const double sweep = angle_of(c);
  path.is_arc_ = true;
  path.start_ = a;
  path.end_ = c;
  path.length_ = path.radius_ * sweep;
  if (through_middle_orientation) {
    path.knots_ = {0.0, path.radius_ * phi_middle, path.length_};
    path.keys_ = {q0, qm, q1};
  } else {
    path.knots_ = {0.0, path.length_};
    path.keys_ = {q0, q1};
  }
  return path;
}

Eigen::Vector3d TaskPath::position(double s_mm) const {
  const double s = std::clamp(s_mm, 0.0, length_);
  if (s == length_) return end_;  // exactly the given end point, without rounding
  if (!is_arc_) return start_ + (s / length_) * (end_ - start_);
  const double phi = s / radius_;
  return centre_ + radius_ * (std::cos(phi) * u_ + std::sin(phi) * v_);
}

Eigen::Quaterniond TaskPath::orientation(double s_mm) const {
  const double s = std::clamp(s_mm, 0.0, length_);
  std::size_t k = 0;
  while (k + 2 < knots_.size() && s > knots_[k + 1]) ++k;
  const double fraction = (s - knots_[k]) / (knots_[k + 1] - knots_[k]);
  return keys_[k].slerp(fraction, keys_[k + 1]);
}

Eigen::Isometry3d TaskPath::pose(double s_mm) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = orientation(s_mm).toRotationMatrix();
  t.translation() = position(s_mm);
  return t;
}

}  // namespace mrtsltp::robot
