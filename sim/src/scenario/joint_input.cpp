// joint_input: the planner's input of a scenario. Joint paths are used as they are; paper cases and
// task-space pieces are rough-interpolated and inverted here (robot/path.hpp), so that `mrtsltp
// check` can tell an unreachable pose before anything runs.
#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/robot/path.hpp"
#include "sections.hpp"

namespace mrtsltp::sim {
namespace {

using scenario_detail::number_text;

// Each piece is inverted on its own, seeded with where the previous one ended, so that an error
// names its piece; the first position of a later piece is the previous one's last and is dropped.
planner::Waypoints task_space_input(const Scenario& scenario) {
  planner::Waypoints input;
  robot::Vector6d seed = scenario.path.ik_seed;
  double start_time = 0;
  for (std::size_t i = 0; i < scenario.path.pieces.size(); ++i) {
    const TaskPiece& piece = scenario.path.pieces[i];
    const std::string where = scenario.file + ":" + std::to_string(piece.line) + ": path.pieces[" +
                              std::to_string(i) + "]: ";
    planner::Waypoints joints;
    try {
      const robot::TaskPath path = scenario_detail::piece_path(piece);
      const robot::SpeedProfile profile = scenario_detail::piece_profile(piece, path.length_mm());
      joints = robot::to_joint_path(robot::paper_robot(),
                                    robot::sample_path(path, profile, scenario.path.rough_period_s),
                                    seed);
    } catch (const robot::KinematicsError& e) {
      throw ScenarioError(where + e.what());
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(where + e.what());
    }
    if (i > 0) {
      Eigen::Index axis = 0;
      const double jump =
          (joints.positions.front() - input.positions.back()).cwiseAbs().maxCoeff(&axis);
      if (jump > robot::kDefaultMaxJointStep) {
        throw ScenarioError(
            where + "no inverse kinematics solution continues the previous piece's branch: joint " +
            std::to_string(axis + 1) + " would jump by " + number_text(jump) +
            " rad where they join");
      }
    }
    for (std::size_t k = i > 0 ? 1 : 0; k < joints.positions.size(); ++k) {
      input.positions.push_back(joints.positions[k]);
      input.times.push_back(start_time + joints.times[k]);
    }
    start_time = input.times.back();
    seed = joints.positions.back();
  }
  return input;
}

}  // namespace

planner::Waypoints joint_input(const Scenario& scenario) {
  switch (scenario.path.source) {
    case PathConfig::Source::Joints: return scenario.path.joints;
    case PathConfig::Source::PaperCase:
      try {
        return robot::paper_joint_path(scenario.path.paper_case);
      } catch (
          const std::exception& e) {  // KinematicsError, or invalid_argument for an unknown case
        throw ScenarioError(scenario.file + ": path.paper_case: " + e.what());
      }
    case PathConfig::Source::TaskSpace: return task_space_input(scenario);
  }
  throw ScenarioError(scenario.file + ": path: no source");
}

}  // namespace mrtsltp::sim
