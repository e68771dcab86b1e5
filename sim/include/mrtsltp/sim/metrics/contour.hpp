// The intended path of a run as exact geometry, and a point's distance from it: the contour error
// that CNC users judge a path by (docs/run-output.md). A path is a chain of pieces, each a line
// segment or a circular arc, in mm; the distance of a point from the path is the smallest of its
// distances from the pieces, each computed in closed form (no sampling).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace mrtsltp::sim {

// The arc p(phi) = centre + radius (cos(phi) u + sin(phi) v), phi in [0, sweep] (u, v orthonormal,
// 0 < sweep < 2 pi).
struct Arc {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = Eigen::Vector3d::UnitY();
  double radius = 0;
  double sweep = 0;
  Eigen::Vector3d at(double phi) const;
};

// The arc of the circle through three points that starts at `start`, passes `middle` and ends at
// `end`. Throws std::invalid_argument for coincident or collinear points.
Arc arc_through(const Eigen::Vector3d& start, const Eigen::Vector3d& middle,
                const Eigen::Vector3d& end);

// Distance of p from the segment [a, b] (a point when a == b).
double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b);
// Distance of p from the arc: from the nearest point of its circle when that lies on the arc,
// else from the nearer end point.
double distance_to_arc(const Eigen::Vector3d& p, const Arc& arc);

class ContourPath {
 public:
  void add_line(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
  void add_arc(const Arc& arc);
  bool empty() const { return pieces_.empty(); }
  std::size_t size() const { return pieces_.size(); }
  // The smallest distance of p from any piece. Exact; pieces whose bounding sphere is farther than
  // the best distance so far are skipped (they cannot be nearer), starting from the piece that
  // was nearest to the previous query, so that a trajectory's points cost a few pieces each.
  double distance(const Eigen::Vector3d& p) const;

 private:
  struct Piece {
    bool is_arc = false;
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // a line's ends
    Arc arc;
    Eigen::Vector3d sphere_centre = Eigen::Vector3d::Zero();  // contains the piece
    double sphere_radius = 0;
  };
  double piece_distance(const Piece& piece, const Eigen::Vector3d& p) const;
  std::vector<Piece> pieces_;
  mutable std::size_t last_nearest_ = 0;
};

// The tool path of a joint-space polyline: forward kinematics `tool` (joints -> mm) of the straight
// joint-space segments between consecutive positions, which is a curve in task space, as a chain
// of chords. A segment's part is halved (down to 2^-20 of the segment) while the curve's points at
// a quarter, half and three quarters of the part lie farther than tolerance_mm from its chord; a
// micrometre is far below the errors measured.
ContourPath joint_polyline_tool_path(
    const std::vector<Eigen::VectorXd>& positions,
    const std::function<Eigen::Vector3d(const Eigen::VectorXd&)>& tool, double tolerance_mm);

}  // namespace mrtsltp::sim
