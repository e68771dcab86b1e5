// Rough interpolation: a path sampled every rough-interpolation period, then mapped to joint
// positions by inverse kinematics with the continuity chooser (the paper's sections 4.3 and 5.2:
// "the positions in joint space are obtained by inverse kinematics of the interpolation points").
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "mrtsltp/robot/path.hpp"

namespace mrtsltp::robot {

TaskSamples sample_path(const TaskPath& path, const SpeedProfile& profile, double period_s) {
  if (!(std::isfinite(period_s) && period_s > 0.0)) {
    throw std::invalid_argument("sample_path: the period must be finite and > 0");
  }
  if (std::abs(profile.length_mm() - path.length_mm()) > 1e-9 * std::max(1.0, path.length_mm())) {
    throw std::invalid_argument("sample_path: the profile's length differs from the path's");
  }
  const double duration = profile.duration_s();
  // A duration within a millionth of a period of a whole number of periods counts as whole, so
  // that 201 periods of 2 ms give exactly 202 samples despite rounding.
  const double periods = duration / period_s;
  const auto whole = static_cast<long>(std::floor(periods + 1e-6));
  const bool aligned = periods - static_cast<double>(whole) <= 1e-6;
  TaskSamples out;
  const auto add = [&](double t) {
    const double s = profile.position(t);
    out.times_s.push_back(t);
    out.arc_length_mm.push_back(s);
    out.poses.push_back(path.pose(s));
  };
  for (long k = 0; k <= whole; ++k) add(static_cast<double>(k) * period_s);
  if (!aligned) add(duration);
  // The last sample is the end of the path whatever the rounding of its time.
  out.arc_length_mm.back() = path.length_mm();
  out.poses.back() = path.pose(path.length_mm());
  return out;
}

planner::Waypoints to_joint_path(const RobotDescription& robot, const TaskSamples& samples,
                                 const Vector6d& seed, double max_step_rad) {
  if (samples.poses.empty()) throw std::invalid_argument("to_joint_path: no samples");
  if (samples.times_s.size() != samples.poses.size()) {
    throw std::invalid_argument("to_joint_path: times and poses differ in number");
  }
  const auto context = [&](std::size_t k, const std::exception& e) {
    std::ostringstream os;
    os << "sample " << k << " of " << samples.poses.size() << " (t = " << samples.times_s[k]
       << " s): " << e.what();
    return KinematicsError(os.str());
  };
  std::vector<Vector6d> starts;
  try {
    starts = inverse_kinematics(robot, samples.poses[0], seed);
  } catch (const KinematicsError& e) {
    throw context(0, e);
  }
  std::stable_sort(starts.begin(), starts.end(), [&](const Vector6d& a, const Vector6d& b) {
    return (a - seed).squaredNorm() < (b - seed).squaredNorm();
  });

  std::string last_failure;
  for (const Vector6d& start : starts) {
    planner::Waypoints out;
    out.times = samples.times_s;
    out.positions.reserve(samples.poses.size());
    out.positions.emplace_back(start);
    Vector6d previous = start;
    std::size_t k = 1;
    try {
      for (; k < samples.poses.size(); ++k) {
        previous = solve_continuous(robot, samples.poses[k], previous, max_step_rad);
        out.positions.emplace_back(previous);
      }
      return out;
    } catch (const KinematicsError& e) {
      last_failure = context(k, e).what();
    }
  }
  throw KinematicsError("no start configuration gives a continuous in-range joint path; with the " +
                        std::to_string(starts.size()) + " candidates the last failed at " +
                        last_failure);
}

}  // namespace mrtsltp::robot
