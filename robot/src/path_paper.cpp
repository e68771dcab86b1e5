// The paper's test paths as data: section 4.3 (arc through three poses, S-type profile, 202 points
// at 2 ms) and section 5.2 (line at 1.25 m/s and arc at 0.8 m/s with a fixed orientation, rough
// interpolation at 2 ms, and the slow runs at 10 ms). See path.hpp for what each case is.
// Every one of these poses is reachable within table 1's ranges (one arm branch, two wrist
// branches); the tests convert all five cases into continuous in-range joint paths.
#include <algorithm>
#include <stdexcept>

#include "mrtsltp/robot/path.hpp"

namespace mrtsltp::robot {
namespace {

// A pose from the paper's 3x4 [R | p] (rows), R projected onto SO(3) since the paper rounds it.
Eigen::Isometry3d paper_pose(const Eigen::Matrix3d& r, const Eigen::Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = nearest_rotation(r);
  t.translation() = p;
  return t;
}

Eigen::Isometry3d paper_pose(std::initializer_list<double> rows) {
  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> m;
  std::copy(rows.begin(), rows.end(), m.data());
  return paper_pose(m.leftCols<3>(), m.col(3));
}

constexpr double kRoughPeriod = 0.002;  // section 4.3 and 5.2: 2 ms
constexpr double kSlowRoughPeriod =
    0.010;  // section 5.2: "set to 10 ms, that is slowing down five times"

TaskPath section_4_3_arc() {
  return TaskPath::arc(paper_pose({-0.898, 0.066, 0.435, 98.09,   //
                                   -0.215, 0.798, -0.563, 55.47,  //
                                   -0.385, -0.599, -0.702, -537.73}),
                       paper_pose({-0.901, -0.001, 0.434, 53.26,  //
                                   0.003, 1.000, 0.009, 380.43,   //
                                   -0.434, 0.009, -0.901, -419.81}),
                       paper_pose({-0.898, -0.066, 0.435, 228.00,  //
                                   0.215, 0.797, 0.564, 87.47,     //
                                   -0.384, 0.600, -0.702, -396.72}),
                       true);
}

Eigen::Isometry3d section_5_2_pose(const Eigen::Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = paper_5_2_orientation();
  t.translation() = p;
  return t;
}

TaskPath section_5_2_line() {
  return TaskPath::line(section_5_2_pose({93.59, 214.0, -63.34}),
                        section_5_2_pose({98.09, 55.47, -537.7}));
}

TaskPath section_5_2_arc() {
  return TaskPath::arc(section_5_2_pose({98.09, 55.47, -537.7}),
                       section_5_2_pose({161.6, 3.531, -407.3}),
                       section_5_2_pose({245.8, 17.6, -270.1}), false);
}

}  // namespace

Eigen::Matrix3d paper_5_2_orientation() {
  Eigen::Matrix3d r;
  r << -0.8979, 0.0653, 0.4354,  //
      -0.2155, 0.7972, -0.5640,  //
      -0.3839, -0.6002, -0.7017;
  return nearest_rotation(r);
}

std::vector<std::string> paper_case_names() {
  return {"4.3-arc", "5.2-line", "5.2-arc", "5.2-line-slow", "5.2-arc-slow"};
}

PaperCase paper_case(const std::string& name) {
  if (name == "4.3-arc") {
    const TaskPath path = section_4_3_arc();
    // 202 samples at 2 ms span 201 periods; accelerate and brake for a third of that each, with
    // jerk phases a third of each (the paper states the S-type shape, not its limits).
    return {name, path,
            SpeedProfile::s_type_with_duration(path.length_mm(), 201 * kRoughPeriod, 1.0 / 3.0,
                                               1.0 / 3.0),
            kRoughPeriod};
  }
  // Section 5.2's speeds, in mm/s; the slow runs keep the points and stretch the period.
  const bool slow = name == "5.2-line-slow" || name == "5.2-arc-slow";
  const double stretch = slow ? kSlowRoughPeriod / kRoughPeriod : 1.0;
  const double period = slow ? kSlowRoughPeriod : kRoughPeriod;
  if (name == "5.2-line" || name == "5.2-line-slow") {
    const TaskPath path = section_5_2_line();
    return {name, path, SpeedProfile::constant(path.length_mm(), 1250.0 / stretch), period};
  }
  if (name == "5.2-arc" || name == "5.2-arc-slow") {
    const TaskPath path = section_5_2_arc();
    return {name, path, SpeedProfile::constant(path.length_mm(), 800.0 / stretch), period};
  }
  std::string known;
  for (const std::string& n : paper_case_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown paper case '" + name + "' (known: " + known + ")");
}

planner::Waypoints paper_joint_path(const std::string& name) {
  const PaperCase c = paper_case(name);
  return to_joint_path(paper_robot(), sample_path(c.path, c.profile, c.period_s));
}

}  // namespace mrtsltp::robot
