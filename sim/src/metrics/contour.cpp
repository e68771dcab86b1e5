#include "mrtsltp/sim/metrics/contour.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrtsltp::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxHalvings = 20;
}  // namespace

Eigen::Vector3d Arc::at(double phi) const {
  return centre + radius * (std::cos(phi) * u + std::sin(phi) * v);
}

Arc arc_through(const Eigen::Vector3d& start, const Eigen::Vector3d& middle,
                const Eigen::Vector3d& end) {
  // The circumcentre of the triangle (start, middle, end), in the plane spanned by its edges.
  const Eigen::Vector3d a = middle - start, b = end - start;
  const Eigen::Vector3d n = a.cross(b);
  const double n2 = n.squaredNorm();
  if (!(n2 > 1e-18 * a.squaredNorm() * b.squaredNorm()) || !(n2 > 0))
    throw std::invalid_argument("arc_through: the three points are coincident or collinear");
  const Eigen::Vector3d offset = (a.squaredNorm() * b.cross(n) + b.squaredNorm() * n.cross(a)) /
                                 (2 * n2);  // from start to the centre
  Arc arc;
  arc.centre = start + offset;
  arc.radius = offset.norm();
  arc.u = -offset / arc.radius;
  arc.v = n.normalized().cross(arc.u);  // turning from start towards middle
  const auto angle = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - arc.centre;
    const double phi = std::atan2(d.dot(arc.v), d.dot(arc.u));
    return phi < 0 ? phi + 2 * kPi : phi;
  };
  arc.sweep = angle(end);
  return arc;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double d2 = d.squaredNorm();
  const double s = d2 > 0 ? std::clamp((p - a).dot(d) / d2, 0.0, 1.0) : 0.0;
  return (p - (a + s * d)).norm();
}

double distance_to_arc(const Eigen::Vector3d& p, const Arc& arc) {
  const Eigen::Vector3d w = p - arc.centre;
  const double x = w.dot(arc.u), y = w.dot(arc.v);
  const double in_plane = std::hypot(x, y);
  const double height2 = std::max(0.0, w.squaredNorm() - in_plane * in_plane);
  if (in_plane == 0) return std::sqrt(height2 + arc.radius * arc.radius);  // every point as near
  double phi = std::atan2(y, x);
  if (phi < 0) phi += 2 * kPi;
  if (phi <= arc.sweep) {  // the circle's nearest point lies on the arc
    const double radial = in_plane - arc.radius;
    return std::sqrt(height2 + radial * radial);
  }
  // Off the arc, the distance grows with the angle from the circle's nearest point both ways: the
  // nearer end point is the nearest point of the arc.
  return std::min((p - arc.at(0)).norm(), (p - arc.at(arc.sweep)).norm());
}

void ContourPath::add_line(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Piece piece;
  piece.a = a;
  piece.b = b;
  piece.sphere_centre = 0.5 * (a + b);
  piece.sphere_radius = 0.5 * (b - a).norm();
  pieces_.push_back(piece);
}

void ContourPath::add_arc(const Arc& arc) {
  Piece piece;
  piece.is_arc = true;
  piece.arc = arc;
  piece.sphere_centre = arc.centre;  // the whole circle lies within its radius
  piece.sphere_radius = arc.radius;
  pieces_.push_back(piece);
}

double ContourPath::piece_distance(const Piece& piece, const Eigen::Vector3d& p) const {
  return piece.is_arc ? distance_to_arc(p, piece.arc) : distance_to_segment(p, piece.a, piece.b);
}

double ContourPath::distance(const Eigen::Vector3d& p) const {
  if (pieces_.empty()) return std::numeric_limits<double>::quiet_NaN();
  double best = piece_distance(pieces_[last_nearest_], p);
  std::size_t nearest = last_nearest_;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Piece& piece = pieces_[i];
    // Every point of the piece is at least this far from p.
    if ((p - piece.sphere_centre).norm() - piece.sphere_radius >= best) continue;
    const double d = piece_distance(piece, p);
    if (d < best) best = d, nearest = i;
  }
  last_nearest_ = nearest;
  return best;
}

namespace {

void add_chords(ContourPath& path,
                const std::function<Eigen::Vector3d(const Eigen::VectorXd&)>& tool,
                const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, const Eigen::Vector3d& pa,
                const Eigen::Vector3d& pb, double tolerance_mm, int halvings) {
  const Eigen::Vector3d pm = tool(0.5 * (qa + qb));
  bool close = true;
  for (const double s : {0.25, 0.5, 0.75}) {
    const Eigen::Vector3d p = s == 0.5 ? pm : tool(qa + s * (qb - qa));
    close = close && distance_to_segment(p, pa, pb) <= tolerance_mm;
  }
  if (close || halvings == kMaxHalvings) {
    path.add_line(pa, pb);
    return;
  }
  const Eigen::VectorXd qm = 0.5 * (qa + qb);
  add_chords(path, tool, qa, qm, pa, pm, tolerance_mm, halvings + 1);
  add_chords(path, tool, qm, qb, pm, pb, tolerance_mm, halvings + 1);
}

}  // namespace

ContourPath joint_polyline_tool_path(
    const std::vector<Eigen::VectorXd>& positions,
    const std::function<Eigen::Vector3d(const Eigen::VectorXd&)>& tool, double tolerance_mm) {
  ContourPath path;
  if (positions.empty()) return path;
  Eigen::Vector3d previous = tool(positions.front());
  if (positions.size() == 1) path.add_line(previous, previous);
  for (std::size_t i = 1; i < positions.size(); ++i) {
    const Eigen::Vector3d next = tool(positions[i]);
    if (positions[i] != positions[i - 1])
      add_chords(path, tool, positions[i - 1], positions[i], previous, next, tolerance_mm, 0);
    previous = next;
  }
  return path;
}

}  // namespace mrtsltp::sim
