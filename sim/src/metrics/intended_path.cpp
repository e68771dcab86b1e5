#include "mrtsltp/sim/metrics/intended_path.hpp"

#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/robot/path.hpp"

namespace mrtsltp::sim {

ContourPath intended_path(const Scenario& scenario) {
  ContourPath path;
  switch (scenario.path.source) {
    case PathConfig::Source::TaskSpace:
      for (const TaskPiece& piece : scenario.path.pieces) {
        if (piece.kind == TaskPiece::Kind::Arc)
          path.add_arc(arc_through(piece.start, piece.middle, piece.end));
        else
          path.add_line(piece.start, piece.end);
      }
      return path;
    case PathConfig::Source::PaperCase: {
      // Any point inside an arc lies on its circle: start, the point half-way and end give it.
      const robot::TaskPath task = robot::paper_case(scenario.path.paper_case).path;
      const double length = task.length_mm();
      if (task.is_arc())
        path.add_arc(
            arc_through(task.position(0), task.position(0.5 * length), task.position(length)));
      else
        path.add_line(task.position(0), task.position(length));
      return path;
    }
    case PathConfig::Source::Joints: {
      const robot::RobotDescription& arm = robot::paper_robot();
      return joint_polyline_tool_path(
          scenario.path.joints.positions,
          [&arm](const Eigen::VectorXd& q) {
            return Eigen::Vector3d(
                robot::forward_kinematics(arm, robot::Vector6d(q)).translation());
          },
          kToolPathToleranceMm);
    }
  }
  return path;
}

}  // namespace mrtsltp::sim
