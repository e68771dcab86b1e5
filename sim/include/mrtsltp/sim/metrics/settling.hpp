// How the tool comes to rest at the end of a run (docs/run-output.md): once the drives' demand has
// stopped for good, how long the tool takes to settle and how much it moves until then.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mrtsltp/robot/kinematics.hpp"

namespace mrtsltp::sim {

// The band around the tool's final position within which it counts as settled, mm: a tenth of a
// small arm's repeatability (ISO 9283, about +-0.02 to 0.1 mm for arms of this size), well above
// the encoder's resolution at the tool (6e-8 rad x 0.5 m = 3e-5 mm).
inline constexpr double kSettleBandMm = 0.01;

struct Settling {
  // Row from which the demand stays exactly constant to the end of the record, and the row from
  // which every later tool position stays within kSettleBandMm of the last one (>= rest_row).
  std::size_t rest_row = 0, settled_row = 0;
  double settling_time_s = 0;        // t[settled_row] - t[rest_row]
  double residual_vibration_mm = 0;  // largest distance between tool positions in those rows
};

// `demand`: per row the drives' position demand; `tool_mm`: per row the tool position. Both the
// size of t, at least one row.
Settling settling(const std::vector<double>& t, const std::vector<robot::Vector6d>& demand,
                  const std::vector<Eigen::Vector3d>& tool_mm);

}  // namespace mrtsltp::sim
