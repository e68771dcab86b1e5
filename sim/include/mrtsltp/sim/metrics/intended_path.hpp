// The path a scenario asks the tool to follow, from which the contour errors are measured: its
// task-space lines and arcs (pieces and paper cases), or, for a joint-space input, the tool path
// of the joint polyline (forward kinematics of its straight joint segments).
#pragma once

#include "mrtsltp/sim/metrics/contour.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

// The tolerance of the chords that stand for a joint polyline's tool path, mm.
inline constexpr double kToolPathToleranceMm = 1e-3;

// Empty when the scenario has no path (a Scenario built in code without one).
ContourPath intended_path(const Scenario& scenario);

}  // namespace mrtsltp::sim
