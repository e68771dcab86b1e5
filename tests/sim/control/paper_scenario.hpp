// The scenario of the simulation's own tests: the bundled robot under the paper's limits (4 rad/s
// and 30 rad/s^2 on every joint) and the paper scenarios' S-filter of 50 taps (docs/simulation.md,
// "Controller"); everything else at its default, for each test to change what it tests.
#pragma once

#include <Eigen/Core>
#include <string>

#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

inline Scenario paper_scenario() {
  Scenario s;
  s.name = "test";
  s.model_file = std::string(MRTSLTP_SOURCE_DIR) + "/models/robot6.xml";
  s.limits = {Eigen::VectorXd::Constant(6, 4.0), Eigen::VectorXd::Constant(6, 30.0)};
  s.planner.filter_taps = 50;
  return s;
}

}  // namespace mrtsltp::sim
