// The contour geometry: exact point-segment and point-arc distances against brute-force sampling
// of the pieces, the circle through three points, the path's pruned search against a plain
// minimum, and the chords of a joint polyline's tool path against the curve.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/sim/metrics/contour.hpp"

namespace mrtsltp::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSamples = 20000;  // brute force: the true distance is at most this far below

Eigen::Vector3d random_point(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

// Sampling a piece of length L every L / kSamples overestimates the distance by at most
// L / (2 kSamples) and never underestimates it.
template <typename At>
double sampled_distance(const Eigen::Vector3d& p, At at) {
  double best = INFINITY;
  for (int i = 0; i <= kSamples; ++i) best = std::min(best, (p - at(double(i) / kSamples)).norm());
  return best;
}

TEST(Contour, SegmentDistanceMatchesSampling) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d a = random_point(rng, 100), b = random_point(rng, 100);
    const Eigen::Vector3d p = random_point(rng, 200);
    const double exact = distance_to_segment(p, a, b);
    const double sampled = sampled_distance(p, [&](double s) { return a + s * (b - a); });
    const double resolution = (b - a).norm() / (2 * kSamples);
    ASSERT_LE(exact, sampled + 1e-9) << trial;
    ASSERT_GE(exact, sampled - resolution - 1e-9) << trial;
  }
  // A degenerate segment is a point.
  EXPECT_DOUBLE_EQ(distance_to_segment({3, 4, 0}, {0, 0, 0}, {0, 0, 0}), 5.0);
}

TEST(Contour, ArcThroughThreePointsPassesThemInOrder) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> angle(0.05, 2 * kPi - 0.05);
  for (int trial = 0; trial < 300; ++trial) {
    // A random circle, and three points on it in turning order.
    const Eigen::Vector3d centre = random_point(rng, 100);
    const Eigen::Vector3d n = random_point(rng, 1).normalized();
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    const double r = 1 + 200 * std::uniform_real_distribution<double>(0, 1)(rng);
    double a1 = angle(rng), a2 = angle(rng);
    if (a1 > a2) std::swap(a1, a2);
    if (a2 - a1 < 0.01) continue;
    const auto on = [&](double phi) {
      return centre + r * (std::cos(phi) * u + std::sin(phi) * v);
    };
    const Arc arc = arc_through(on(0), on(a1), on(a2));
    EXPECT_NEAR((arc.centre - centre).norm(), 0, 1e-7 * r) << trial;
    EXPECT_NEAR(arc.radius, r, 1e-7 * r);
    EXPECT_NEAR(arc.sweep, a2, 1e-7);
    EXPECT_NEAR((arc.at(0) - on(0)).norm(), 0, 1e-7 * r);
    EXPECT_NEAR((arc.at(arc.sweep) - on(a2)).norm(), 0, 1e-7 * r);
    EXPECT_NEAR(distance_to_arc(on(a1), arc), 0, 1e-7 * r) << "the middle lies on the arc";
  }
  EXPECT_THROW(arc_through({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), std::invalid_argument);
  EXPECT_THROW(arc_through({0, 0, 0}, {0, 0, 0}, {2, 2, 2}), std::invalid_argument);
}

TEST(Contour, ArcDistanceMatchesSampling) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    Arc arc;
    arc.centre = random_point(rng, 50);
    const Eigen::Vector3d n = random_point(rng, 1).normalized();
    arc.u = n.unitOrthogonal();
    arc.v = n.cross(arc.u);
    arc.radius = 1 + 100 * unit(rng);
    arc.sweep = 0.01 + (2 * kPi - 0.02) * unit(rng);
    // Points anywhere, near the circle, on its axis and in its plane.
    Eigen::Vector3d p = random_point(rng, 200);
    if (trial % 4 == 1) p = arc.at(2 * kPi * unit(rng)) + random_point(rng, 3);
    if (trial % 4 == 2) p = arc.centre + (unit(rng) - 0.5) * 100 * n;
    if (trial % 4 == 3)
      p = arc.centre + 3 * arc.radius * unit(rng) * arc.at(7 * unit(rng)).normalized();
    const double exact = distance_to_arc(p, arc);
    const double sampled = sampled_distance(p, [&](double s) { return arc.at(s * arc.sweep); });
    const double resolution = arc.radius * arc.sweep / (2 * kSamples);
    ASSERT_LE(exact, sampled + 1e-9) << trial;
    ASSERT_GE(exact, sampled - resolution - 1e-9) << trial;
  }
}

TEST(Contour, PathDistanceIsTheSmallestOverItsPieces) {
  std::mt19937_64 rng(4);
  ContourPath path;
  std::vector<Eigen::Vector3d> corners{random_point(rng, 100)};
  for (int i = 0; i < 200; ++i) corners.push_back(corners.back() + random_point(rng, 5));
  for (std::size_t i = 1; i < corners.size(); ++i) path.add_line(corners[i - 1], corners[i]);
  const Arc arc = arc_through({0, 0, 0}, {50, 50, 0}, {100, 0, 0});
  path.add_arc(arc);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p = random_point(rng, 150);
    double plain = distance_to_arc(p, arc);
    for (std::size_t i = 1; i < corners.size(); ++i)
      plain = std::min(plain, distance_to_segment(p, corners[i - 1], corners[i]));
    ASSERT_DOUBLE_EQ(path.distance(p), plain) << trial;
  }
  EXPECT_TRUE(std::isnan(ContourPath().distance({0, 0, 0})));
}

TEST(Contour, JointPolylineToolPathFollowsTheCurveWithinItsTolerance) {
  const robot::RobotDescription& arm = robot::paper_robot();
  const auto tool = [&arm](const Eigen::VectorXd& q) {
    return Eigen::Vector3d(robot::forward_kinematics(arm, robot::Vector6d(q)).translation());
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::VectorXd> positions;
  for (int i = 0; i < 6; ++i) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q[j] = u(rng);
    positions.push_back(q);  // long joint segments: curved tool paths
  }
  constexpr double kTolerance = 1e-3;
  const ContourPath path = joint_polyline_tool_path(positions, tool, kTolerance);
  EXPECT_GT(path.size(), positions.size() * 8) << "long joint segments need many chords";
  // Every point of the curve lies near the chords: within the tolerance, plus what the halving
  // test misses between its sample points (second order: far below it at this density).
  double worst = 0;
  for (std::size_t i = 1; i < positions.size(); ++i) {
    for (int s = 0; s <= 2000; ++s) {
      const Eigen::VectorXd q = positions[i - 1] + (s / 2000.0) * (positions[i] - positions[i - 1]);
      worst = std::max(worst, path.distance(tool(q)));
    }
  }
  EXPECT_LE(worst, 2 * kTolerance);
  // And the chords' corners are on the curve: the path's own ends are the tool's.
  EXPECT_NEAR(path.distance(tool(positions.front())), 0, 1e-12);
  EXPECT_NEAR(path.distance(tool(positions.back())), 0, 1e-12);
  // A coarser tolerance gives fewer chords: the tolerance is what decides.
  EXPECT_LT(joint_polyline_tool_path(positions, tool, 1.0).size(), path.size());
}

}  // namespace
}  // namespace mrtsltp::sim
