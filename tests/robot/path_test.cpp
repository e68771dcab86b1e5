// Task-space paths and rough interpolation (robot/path): sampled points on the geometric line or
// circle, orientation by slerp through the key poses, speed profiles within their limits, and the
// paper's cases of sections 4.3 and 5.2 as continuous in-range joint paths of the expected lengths.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "mrtsltp/robot/path.hpp"

namespace mrtsltp::robot {
namespace {

Eigen::Isometry3d pose_at(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.toRotationMatrix();
  t.translation() = p;
  return t;
}

Eigen::Vector3d random_point(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-500.0, 500.0);
  return {u(rng), u(rng), u(rng)};
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

TEST(Path, LineSamplesLieOnTheSegmentAtTheirArcLength) {
  std::mt19937_64 rng(1);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d a = random_point(rng);
    const Eigen::Vector3d b = random_point(rng);
    const TaskPath line = TaskPath::line(pose_at(a, Eigen::Quaterniond::UnitRandom()),
                                         pose_at(b, Eigen::Quaterniond::UnitRandom()));
    ASSERT_NEAR(line.length_mm(), (b - a).norm(), 1e-9);
    const Eigen::Vector3d dir = (b - a).normalized();
    for (int k = 0; k <= 50; ++k) {
      const double s = line.length_mm() * k / 50.0;
      const Eigen::Vector3d p = line.position(s);
      ASSERT_LT((p - a - dir * dir.dot(p - a)).norm(), 1e-9);  // on the line
      ASSERT_NEAR((p - a).norm(), s, 1e-9);                    // at its arc length from the start
    }
    ASSERT_EQ(line.position(line.length_mm()), b);
  }
}

TEST(Path, ArcSamplesLieOnTheCircleThroughTheThreePoints) {
  std::mt19937_64 rng(2);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d a = random_point(rng);
    const Eigen::Vector3d b = random_point(rng);
    const Eigen::Vector3d c = random_point(rng);
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-3 * (b - a).norm() * (c - a).norm()) continue;
    // Centre from the linear system: equidistant from a, b, c and in their plane.
    Eigen::Matrix3d m;
    m.row(0) = 2.0 * (b - a).transpose();
    m.row(1) = 2.0 * (c - a).transpose();
    m.row(2) = normal.transpose();
    const Eigen::Vector3d rhs(b.squaredNorm() - a.squaredNorm(), c.squaredNorm() - a.squaredNorm(),
                              normal.dot(a));
    const Eigen::Vector3d centre = m.fullPivLu().solve(rhs);
    const double radius = (a - centre).norm();

    const TaskPath arc = TaskPath::arc(pose_at(a, Eigen::Quaterniond::Identity()),
                                       pose_at(b, Eigen::Quaterniond::Identity()),
                                       pose_at(c, Eigen::Quaterniond::Identity()));
    double chord_sum = 0.0;
    double closest_to_middle = 1e9;
    Eigen::Vector3d previous = a;
    const int steps = 4000;
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector3d p = arc.position(arc.length_mm() * k / steps);
      ASSERT_NEAR((p - centre).norm(), radius, 1e-7 * std::max(1.0, radius));
      ASSERT_NEAR(normal.normalized().dot(p - a), 0.0, 1e-7 * std::max(1.0, radius));
      chord_sum += (p - previous).norm();
      closest_to_middle = std::min(closest_to_middle, (p - b).norm());
      previous = p;
    }
    ASSERT_LT((arc.position(0.0) - a).norm(), 1e-9);
    ASSERT_EQ(arc.position(arc.length_mm()), c);
    // The arc is the one through the middle point, and its length is its own arc length.
    ASSERT_LT(closest_to_middle, arc.length_mm() / steps);
    ASSERT_NEAR(chord_sum, arc.length_mm(), 1e-5 * arc.length_mm());
  }
}

TEST(Path, OrientationSlerpsThroughTheMiddlePose) {
  std::mt19937_64 rng(3);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Quaterniond q0 = Eigen::Quaterniond::UnitRandom();
    const Eigen::Quaterniond qm = Eigen::Quaterniond::UnitRandom();
    const Eigen::Quaterniond q1 = Eigen::Quaterniond::UnitRandom();
    const Eigen::Vector3d a(0, 0, 0), b(100, 100, 0),
        c(200, 0, 0);  // middle at a quarter turn of 180
    const TaskPath through = TaskPath::arc(pose_at(a, q0), pose_at(b, qm), pose_at(c, q1), true);
    const TaskPath direct = TaskPath::arc(pose_at(a, q0), pose_at(b, qm), pose_at(c, q1), false);
    const double half = through.length_mm() / 2.0;  // b is halfway along this semicircle
    ASSERT_LT(angle_between(through.orientation(0.0), q0), 1e-9);
    ASSERT_LT(angle_between(through.orientation(half), qm), 1e-9);
    ASSERT_LT(angle_between(through.orientation(through.length_mm()), q1), 1e-9);
    // Constant angular rate on each half (slerp), i.e. angle proportional to arc length.
    for (int k = 0; k <= 20; ++k) {
      const double f = k / 20.0;
      ASSERT_NEAR(angle_between(through.orientation(f * half), q0), f * angle_between(qm, q0),
                  1e-9);
      ASSERT_NEAR(angle_between(direct.orientation(f * direct.length_mm()), q0),
                  f * angle_between(q1, q0), 1e-9);
    }
  }
}

TEST(Path, DegenerateGeometryIsRejected) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const auto arc_error = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
    try {
      TaskPath::arc(pose_at(a, q), pose_at(b, q), pose_at(c, q));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(arc_error({0, 0, 0}, {1, 1, 1}, {3, 3, 3}).find("collinear"), std::string::npos);
  EXPECT_NE(arc_error({0, 0, 0}, {5, 0, 0}, {-7, 0, 0}).find("collinear"), std::string::npos);
  EXPECT_NE(arc_error({1, 2, 3}, {1, 2, 3}, {4, 5, 0}).find("coincide"), std::string::npos);
  EXPECT_THROW(TaskPath::line(pose_at({1, 2, 3}, q), pose_at({1, 2, 3}, q)), std::invalid_argument);
  Eigen::Isometry3d skew = pose_at({1, 2, 3}, q);
  skew.linear() *= 1.1;
  EXPECT_THROW(TaskPath::line(skew, pose_at({0, 0, 0}, q)), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::trapezoidal(100.0, -1.0, 10.0), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::s_type(100.0, 1.0, 10.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::s_type_with_duration(100.0, 1.0, 0.6, 0.3), std::invalid_argument);
}

// Checks a profile by finite differences: starts at 0 at rest, ends at its length at rest, never
// goes back, and keeps |v|, |a| (and |jerk| when j_max > 0) within the limits.
void expect_profile_within(const SpeedProfile& p, double v_max, double a_max, double j_max) {
  const int steps = 20000;
  const double dt = p.duration_s() / steps;
  ASSERT_EQ(p.position(0.0), 0.0);
  ASSERT_EQ(p.position(p.duration_s()), p.length_mm());
  ASSERT_NEAR(p.velocity(0.0), 0.0, 1e-9 * v_max);
  ASSERT_NEAR(p.velocity(p.duration_s()), 0.0, 1e-6 * v_max);
  double previous_s = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    const double s = p.position(t);
    ASSERT_GE(s, previous_s - 1e-12 * p.length_mm()) << "t = " << t;
    ASSERT_LE(p.velocity(t), v_max * (1 + 1e-9));
    ASSERT_GE(p.velocity(t), -1e-9 * v_max);
    ASSERT_LE(std::abs(p.acceleration(t)), a_max * (1 + 1e-9));
    // The derivative of the position is the velocity (mid-point difference).
    ASSERT_NEAR((s - previous_s) / dt, p.velocity(t - dt / 2), 1e-6 * v_max + a_max * dt);
    if (j_max > 0) {
      ASSERT_LE(std::abs(p.acceleration(t) - p.acceleration(t - dt)) / dt, j_max * (1 + 1e-6))
          << "t = " << t;
    }
    previous_s = s;
  }
}

TEST(Path, TrapezoidalProfileRespectsItsLimits) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> length(1.0, 2000.0), v(10.0, 3000.0), a(100.0, 50000.0);
  for (int n = 0; n < 100; ++n) {
    const double l = length(rng), vm = v(rng), am = a(rng);
    const SpeedProfile p = SpeedProfile::trapezoidal(l, vm, am);
    expect_profile_within(p, vm, am, 0.0);
    // Time-optimal: it cruises at v_max when the path is long enough, else peaks at sqrt(a L).
    ASSERT_NEAR(p.peak_velocity(), std::min(vm, std::sqrt(am * l)), 1e-9 * vm);
    ASSERT_NEAR(p.duration_s(), p.peak_velocity() / am + l / p.peak_velocity(), 1e-9);
  }
}

TEST(Path, STypeProfileRespectsItsLimits) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> length(1.0, 2000.0), v(10.0, 3000.0), a(100.0, 50000.0),
      j(1e3, 1e7);
  int cruising = 0;
  for (int n = 0; n < 100; ++n) {
    const double l = length(rng), vm = v(rng), am = a(rng), jm = j(rng);
    const SpeedProfile p = SpeedProfile::s_type(l, vm, am, jm);
    expect_profile_within(p, vm, am, jm);
    // The limits bind: either the peak speed is v_max or the path is too short to reach it, in
    // which case the profile has no cruise and the peak acceleration is a_max or jerk-limited.
    if (std::abs(p.peak_velocity() - vm) < 1e-9 * vm) {
      ++cruising;
    } else {
      ASSERT_LT(p.peak_velocity(), vm);
      const double t_mid = p.duration_s() / 2;
      ASSERT_NEAR(p.velocity(t_mid), p.peak_velocity(), 1e-6 * vm);
    }
  }
  EXPECT_GT(cruising, 10);
}

TEST(Path, STypeProfileOfAGivenDuration) {
  const SpeedProfile p = SpeedProfile::s_type_with_duration(925.0, 0.402, 1.0 / 3.0, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.duration_s(), 0.402);
  expect_profile_within(p, p.peak_velocity(), p.peak_acceleration(), 1e12);
  // Cruise speed v with distance v (T - T_a).
  EXPECT_NEAR(p.peak_velocity(), 925.0 / (0.402 * 2.0 / 3.0), 1e-9);
  EXPECT_NEAR(p.velocity(0.402 / 2), p.peak_velocity(), 1e-9);
}

TEST(Path, SamplingEveryPeriodEndsAtTheEnd) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const TaskPath line = TaskPath::line(pose_at({0, 0, 0}, q), pose_at({100, 0, 0}, q));
  // 100 mm at 30 mm/s: 3.333 s, so samples every 0.5 s up to 3.0 s and the end at 3.333 s.
  const TaskSamples s = sample_path(line, SpeedProfile::constant(100.0, 30.0), 0.5);
  ASSERT_EQ(s.times_s.size(), 8u);
  for (int k = 0; k < 7; ++k) EXPECT_DOUBLE_EQ(s.times_s[k], 0.5 * k);
  EXPECT_DOUBLE_EQ(s.times_s.back(), 100.0 / 30.0);
  EXPECT_EQ(s.poses.back().translation(), Eigen::Vector3d(100, 0, 0));
  for (std::size_t k = 0; k < s.poses.size(); ++k) {
    EXPECT_NEAR(s.poses[k].translation().x(), std::min(100.0, 30.0 * s.times_s[k]), 1e-9);
  }
  EXPECT_THROW(sample_path(line, SpeedProfile::constant(90.0, 30.0), 0.5), std::invalid_argument);
  EXPECT_THROW(sample_path(line, SpeedProfile::constant(100.0, 30.0), 0.0), std::invalid_argument);
}

// A joint path that is continuous, in range, reproduces the sampled poses by FK, and starts and
// ends where the paper's poses say.
void expect_continuous_in_range(const planner::Waypoints& path, const TaskSamples& task,
                                double max_step) {
  ASSERT_EQ(path.positions.size(), task.poses.size());
  ASSERT_EQ(path.times, task.times_s);
  for (std::size_t k = 0; k < path.positions.size(); ++k) {
    const Vector6d q = path.positions[k];
    ASSERT_TRUE(in_range(paper_robot(), q)) << k;
    const Eigen::Isometry3d fk = forward_kinematics(paper_robot(), q);
    ASSERT_LT((fk.translation() - task.poses[k].translation()).norm(), 1e-8) << k;
    ASSERT_LT((fk.linear() - task.poses[k].linear()).norm(), 1e-10) << k;
    if (k > 0) {
      ASSERT_LT((path.positions[k] - path.positions[k - 1]).cwiseAbs().maxCoeff(), max_step) << k;
      ASSERT_GT(path.times[k], path.times[k - 1]);
    }
  }
}

TEST(Path, PaperSection43ArcIs202PointsAt2ms) {
  const PaperCase c = paper_case("4.3-arc");
  const TaskSamples task = sample_path(c.path, c.profile, c.period_s);
  const planner::Waypoints path = paper_joint_path("4.3-arc");
  ASSERT_EQ(path.positions.size(), 202u);
  for (std::size_t k = 0; k < path.times.size(); ++k) EXPECT_NEAR(path.times[k], 0.002 * k, 1e-12);
  expect_continuous_in_range(path, task, 0.05);
  EXPECT_LT((task.poses.front().translation() - Eigen::Vector3d(98.09, 55.47, -537.73)).norm(),
            1e-9);
  EXPECT_LT((task.poses.back().translation() - Eigen::Vector3d(228.00, 87.47, -396.72)).norm(),
            1e-9);
  // Passes the middle point: within half the largest sample spacing of it.
  double closest = 1e9;
  double spacing = 0.0;
  for (std::size_t k = 0; k < task.poses.size(); ++k) {
    closest = std::min(
        closest, (task.poses[k].translation() - Eigen::Vector3d(53.26, 380.43, -419.81)).norm());
    if (k > 0)
      spacing =
          std::max(spacing, (task.poses[k].translation() - task.poses[k - 1].translation()).norm());
  }
  EXPECT_LT(closest, spacing / 2 + 1e-9);
  // S-type: starts and ends at rest, the end of tool speed peaks in the middle.
  EXPECT_NEAR(c.profile.velocity(0.0), 0.0, 1e-9);
  EXPECT_NEAR(c.profile.velocity(0.201), c.profile.peak_velocity(), 1e-9);
}

TEST(Path, PaperSection52LineAndArc) {
  const Eigen::Matrix3d r = paper_5_2_orientation();
  struct Expected {
    const char* name;
    Eigen::Vector3d start, end;
    double speed_mm_s;
  };
  for (const Expected& e :
       {Expected{"5.2-line", {93.59, 214, -63.34}, {98.09, 55.47, -537.7}, 1250.0},
        Expected{"5.2-arc", {98.09, 55.47, -537.7}, {245.8, 17.6, -270.1}, 800.0}}) {
    SCOPED_TRACE(e.name);
    const PaperCase c = paper_case(e.name);
    const TaskSamples task = sample_path(c.path, c.profile, c.period_s);
    const planner::Waypoints path = paper_joint_path(e.name);
    // Every 2 ms a step of speed * 2 ms, and the end: ceil(L / step) + 1 points.
    const double step = e.speed_mm_s * 0.002;
    ASSERT_EQ(path.positions.size(),
              static_cast<std::size_t>(std::ceil(c.path.length_mm() / step)) + 1);
    expect_continuous_in_range(path, task, 0.05);
    EXPECT_LT((task.poses.front().translation() - e.start).norm(), 1e-9);
    EXPECT_LT((task.poses.back().translation() - e.end).norm(), 1e-9);
    for (std::size_t k = 1; k < task.poses.size(); ++k) {
      EXPECT_LT((task.poses[k].linear() - r).norm(), 1e-12);  // fixed orientation
      const double d = (task.poses[k].translation() - task.poses[k - 1].translation()).norm();
      const double dt = task.times_s[k] - task.times_s[k - 1];
      EXPECT_NEAR(d / dt, e.speed_mm_s, 1e-3 * e.speed_mm_s) << k;  // chord of the arc ~ arc
    }
    // The slow run: the same points, five times the time.
    const planner::Waypoints slow = paper_joint_path(std::string(e.name) + "-slow");
    ASSERT_EQ(slow.positions.size(), path.positions.size());
    for (std::size_t k = 0; k < path.positions.size(); ++k) {
      EXPECT_LT((slow.positions[k] - path.positions[k]).cwiseAbs().maxCoeff(), 1e-9) << k;
      EXPECT_NEAR(slow.times[k], 5.0 * path.times[k], 1e-12) << k;
    }
  }
  // Section 5.2 says the line is 500 mm long.
  EXPECT_NEAR(paper_case("5.2-line").path.length_mm(), 500.0, 0.5);
  EXPECT_THROW(paper_case("5.3-spiral"), std::invalid_argument);
}

TEST(Path, JointPathFailuresNameTheSample) {
  const auto failure = [](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
    a.linear() = paper_5_2_orientation();
    a.translation() = from;
    Eigen::Isometry3d b = a;
    b.translation() = to;
    const TaskPath line = TaskPath::line(a, b);
    try {
      to_joint_path(paper_robot(),
                    sample_path(line, SpeedProfile::constant(line.length_mm(), 1000.0), 0.01));
    } catch (const KinematicsError& e) {
      return std::string(e.what());
    }
    return std::string("converted");
  };
  // Starting out of reach: the first sample.
  const std::string far = failure({1500.0, 55.47, -537.7}, {98.09, 55.47, -537.7});
  EXPECT_NE(far.find("sample 0 of"), std::string::npos) << far;
  EXPECT_NE(far.find("out of reach"), std::string::npos) << far;
  // Moving away along x: every start branch runs into a joint range before the reach ends.
  const std::string branch = failure({98.09, 55.47, -537.7}, {1500.0, 55.47, -537.7});
  EXPECT_NE(branch.find("sample 9 of"), std::string::npos) << branch;
  EXPECT_NE(branch.find("branch of the path ends"), std::string::npos) << branch;
}

}  // namespace
}  // namespace mrtsltp::robot
