// The results of a synthetic sweep for the sweep report's tests: a grid of
// planner.filter_taps x limits.max_acceleration_rad_s2 whose figures are known functions of the
// two values, the residual vibration known for no variant and the settling time for some.
#pragma once

#include <string>
#include <vector>

#include "mrtsltp/report/files/suite.hpp"

namespace mrtsltp::report::test {

inline const std::vector<double> kSweepTaps = {0, 20, 40};
inline const std::vector<double> kSweepAccelerations = {20, 30};

inline ScenarioResult sweep_variant(double taps, double acceleration) {
  char name[96];
  std::snprintf(name, sizeof name, "arc-filter_taps_%g-max_acceleration_rad_s2_%g", taps,
                acceleration);
  ScenarioResult r;
  r.scenario = name;
  r.directory = name;
  r.passed = taps < 40;
  r.end = "finished";
  r.sweep = "arc";
  char text[32];
  std::snprintf(text, sizeof text, "%g", taps);
  r.variant.emplace_back("planner.filter_taps", text);
  std::snprintf(text, sizeof text, "%g", acceleration);
  r.variant.emplace_back("limits.max_acceleration_rad_s2", text);
  const double slow = 1 + taps / 100;
  r.figures = {{"max_joint_error_rad.overall", 1e-4 * acceleration / slow},
               {"max_controller_frame_joint_error_rad.overall", 3e-4 * acceleration},
               {"max_cartesian_error_mm", 0.01 * acceleration},
               {"max_controller_frame_cartesian_error_mm", 0.03 * acceleration},
               {"max_load_side_cartesian_error_mm", 0.011 * acceleration},
               {"max_preset_contour_error_mm", 0.001 * taps},
               {"max_contour_error_mm", 0.002 * taps + 0.01},
               {"duration_s", 0.7 * slow + 10 / acceleration},
               {"demand_rest_s", 0.6 + 0.002 * taps + 5 / acceleration},
               {"max_torque_ratio", 0.02 * acceleration / slow}};
  if (taps > 0) r.figures["settling_time_s"] = 0.1 / slow;
  return r;
}

// The grid, the last key varying fastest, with a result outside the sweep first.
inline std::vector<ScenarioResult> sweep_results() {
  std::vector<ScenarioResult> results;
  ScenarioResult plain;
  plain.scenario = "line";
  plain.directory = "line";
  plain.passed = true;
  plain.figures = {{"duration_s", 1.0}};
  results.push_back(plain);
  for (double taps : kSweepTaps) {
    for (double acceleration : kSweepAccelerations)
      results.push_back(sweep_variant(taps, acceleration));
  }
  return results;
}

}  // namespace mrtsltp::report::test
