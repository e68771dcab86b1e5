// The task-space pieces of a path: lines and arcs with their orientations and speed profiles.
// Pieces are joined: each starts where the previous one ended, in position and orientation, so a
// later piece may leave out its start (and its orientation, which then stays constant); a start it
// does give must match. Geometry and profile are built here once so that a collinear arc or a
// zero-length line is reported at load time, at its piece.
#include <Eigen/Geometry>

#include <cmath>

#include "mrtsltp/robot/kinematics.hpp"
#include "sections.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

// How close a piece's given start must be to the previous end.
constexpr double kJoinTolerance = 1e-6;  // mm, and rad for the orientation
// How far from orthonormal a given matrix may be: the paper prints its matrices to 3 decimals.
constexpr double kRotationTolerance = 1e-2;

Eigen::Vector3d read_point(const Value& value) {
  const std::vector<double> xyz = value.numbers(3);
  return {xyz[0], xyz[1], xyz[2]};
}

// 3 rows of 3 numbers (projected onto the nearest rotation), or {rpy_rad: [roll, pitch, yaw]}:
// R = Rz(yaw) Ry(pitch) Rx(roll), rotations about the fixed base axes x, then y, then z.
Eigen::Matrix3d read_orientation(const Value& value) {
  if (value.is_map()) {
    const std::vector<double> rpy = value.map({"rpy_rad"}).require("rpy_rad").numbers(3);
    return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
  if (!value.is_list())
    value.fail("expected a rotation (3 rows of 3 numbers, or {rpy_rad: [r, p, y]}), got " +
               value.describe());
  Eigen::Matrix3d r;
  const std::vector<Value> rows = value.list(3);
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> row = rows[static_cast<std::size_t>(i)].numbers(3);
    r.row(i) << row[0], row[1], row[2];
  }
  const double error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(error <= kRotationTolerance) || !(r.determinant() > 0)) {
    value.fail("is not a rotation matrix (max |R^T R - I| = " + number_text(error) +
               ", det = " + number_text(r.determinant()) + ")");
  }
  return robot::nearest_rotation(r);
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The orientation an arc has at its middle point when the file gives only its start and end: the
// slerp from start to end at the middle's fraction of the arc, so that slerping start -> middle ->
// end is the same as start -> end over the whole arc. The fraction is the ratio of central angles,
// each twice the inscribed angle at the third point.
Eigen::Matrix3d interpolated_middle(const TaskPiece& p) {
  const double to_middle = angle_between(p.start - p.end, p.middle - p.end);
  const double to_end = angle_between(p.middle - p.start, p.end - p.start);
  // Collinear points have no circle: any fraction will do, TaskPath::arc rejects them.
  const double fraction = to_middle + to_end > 0 ? to_middle / (to_middle + to_end) : 0.5;
  return Eigen::Quaterniond(p.start_orientation)
      .slerp(fraction, Eigen::Quaterniond(p.end_orientation))
      .toRotationMatrix();
}

const std::vector<std::string> kOrientationKeys = {"orientation", "start_orientation",
                                                   "middle_orientation", "end_orientation"};

void read_orientations(const Map& map, TaskPiece& piece, const TaskPiece* previous,
                       const std::string& previous_name) {
  const std::optional<Value> whole = map.get("orientation");
  if (whole) {
    for (std::size_t k = 1; k < kOrientationKeys.size(); ++k) {
      if (auto v = map.get(kOrientationKeys[k]))
        v->fail("give either orientation (the whole piece) or start/middle/end_orientation");
    }
  }
  const std::optional<Value> start = whole ? whole : map.get("start_orientation");
  if (start) {
    piece.start_orientation = read_orientation(*start);
    if (previous) {
      const double angle = rotation_angle(previous->end_orientation, piece.start_orientation);
      if (angle > kJoinTolerance) {
        start->fail("the piece starts turned " + number_text(angle) + " rad from where " +
                    previous_name +
                    " ends; leave the start orientation out and give end_orientation to turn along "
                    "the piece");
      }
    }
  } else if (previous) {
    piece.start_orientation = previous->end_orientation;
  } else {
    map.self().fail("the first piece needs its orientation (orientation, or start_orientation)");
  }
  if (whole) {
    piece.middle_orientation = piece.end_orientation = piece.start_orientation;
    return;
  }
  const std::optional<Value> end = map.get("end_orientation");
  piece.end_orientation = end ? read_orientation(*end) : piece.start_orientation;
  if (const std::optional<Value> middle = map.get("middle_orientation")) {
    if (piece.kind == TaskPiece::Kind::Line) middle->fail("only arcs have a middle orientation");
    piece.middle_orientation = read_orientation(*middle);
  } else if (piece.kind == TaskPiece::Kind::Arc) {
    piece.middle_orientation = interpolated_middle(piece);
  }
}

void read_positions(const Map& map, TaskPiece& piece, const TaskPiece* previous,
                    const std::string& previous_name) {
  if (const std::optional<Value> start = map.get("start_mm")) {
    piece.start = read_point(*start);
    if (previous && (piece.start - previous->end).norm() > kJoinTolerance) {
      start->fail("the piece starts " + number_text((piece.start - previous->end).norm()) +
                  " mm from where " + previous_name + " ends; leave start_mm out to join them");
    }
  } else if (previous) {
    piece.start = previous->end;
  } else {
    map.require("start_mm");  // fails: the first piece has no previous end to start from
  }
  if (piece.kind == TaskPiece::Kind::Arc) {
    piece.middle = read_point(map.require("middle_mm"));
  } else if (const std::optional<Value> middle = map.get("middle_mm")) {
    middle->fail("only arcs have a middle point");
  }
  piece.end = read_point(map.require("end_mm"));
}

void read_profile(const Map& map, TaskPiece& piece) {
  piece.speed_mm_s = map.require("speed_mm_s").positive();
  std::string profile = "constant";
  if (const std::optional<Value> v = map.get("profile"))
    profile = v->choice({"constant", "trapezoidal", "s_type"});
  piece.profile = profile == "constant"      ? TaskPiece::Profile::Constant
                  : profile == "trapezoidal" ? TaskPiece::Profile::Trapezoidal
                                             : TaskPiece::Profile::SType;
  const bool needs_accel = piece.profile != TaskPiece::Profile::Constant;
  const bool needs_jerk = piece.profile == TaskPiece::Profile::SType;
  if (needs_accel) {
    piece.accel_mm_s2 = map.require("accel_mm_s2").positive();
  } else if (const std::optional<Value> v = map.get("accel_mm_s2")) {
    v->fail("only used with profile trapezoidal or s_type");
  }
  if (needs_jerk) {
    piece.jerk_mm_s3 = map.require("jerk_mm_s3").positive();
  } else if (const std::optional<Value> v = map.get("jerk_mm_s3")) {
    v->fail("only used with profile s_type");
  }
}

}  // namespace

robot::TaskPath piece_path(const TaskPiece& piece) {
  const auto pose = [](const Eigen::Vector3d& p, const Eigen::Matrix3d& r) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = r;
    t.translation() = p;
    return t;
  };
  if (piece.kind == TaskPiece::Kind::Line) {
    return robot::TaskPath::line(pose(piece.start, piece.start_orientation),
                                 pose(piece.end, piece.end_orientation));
  }
  return robot::TaskPath::arc(pose(piece.start, piece.start_orientation),
                              pose(piece.middle, piece.middle_orientation),
                              pose(piece.end, piece.end_orientation), true);
}

robot::SpeedProfile piece_profile(const TaskPiece& piece, double length_mm) {
  switch (piece.profile) {
    case TaskPiece::Profile::Trapezoidal:
      return robot::SpeedProfile::trapezoidal(length_mm, piece.speed_mm_s, piece.accel_mm_s2);
    case TaskPiece::Profile::SType:
      return robot::SpeedProfile::s_type(length_mm, piece.speed_mm_s, piece.accel_mm_s2,
                                         piece.jerk_mm_s3);
    case TaskPiece::Profile::Constant: break;
  }
  return robot::SpeedProfile::constant(length_mm, piece.speed_mm_s);
}

std::vector<TaskPiece> read_pieces(const Value& list, double rough_period_s) {
  std::vector<TaskPiece> pieces;
  const std::vector<Value> entries = list.list();
  if (entries.empty()) list.fail("needs at least one piece");
  double positions = 0;  // rough-interpolation points the pieces will make
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Value& entry = entries[i];
    const Map map = entry.map({"kind", "start_mm", "middle_mm", "end_mm", "orientation",
                               "start_orientation", "middle_orientation", "end_orientation",
                               "speed_mm_s", "profile", "accel_mm_s2", "jerk_mm_s3"});
    TaskPiece piece;
    piece.line = entry.line();
    piece.kind = map.require("kind").choice({"line", "arc"}) == "line" ? TaskPiece::Kind::Line
                                                                       : TaskPiece::Kind::Arc;
    const TaskPiece* previous = pieces.empty() ? nullptr : &pieces.back();
    const std::string previous_name = list.field() + "[" + std::to_string(i - 1) + "]";
    read_positions(map, piece, previous, previous_name);
    read_orientations(map, piece, previous, previous_name);
    read_profile(map, piece);
    double duration = 0;
    check_with_library(entry, [&] {
      duration = piece_profile(piece, piece_path(piece).length_mm()).duration_s();
    });
    positions += duration / rough_period_s + 1;
    if (positions > static_cast<double>(kMaxPositions)) {
      entry.fail("the pieces up to this one make more than " + std::to_string(kMaxPositions) +
                 " positions at rough_period_s " + number_text(rough_period_s) +
                 " s; raise the speed or the period");
    }
    pieces.push_back(piece);
  }
  return pieces;
}

}  // namespace mrtsltp::sim::scenario_detail
