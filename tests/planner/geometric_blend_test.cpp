// The geometric blend (planner/src/geometric_blend.hpp) on random corners: its traversal stays
// within every limit at every instant, ends within its exit bound, and its entry bound is the
// largest; it is the paper's parabola when the knots are equal.
#include "geometric_blend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "segment.hpp"
#include "transition.hpp"

namespace mrtsltp::planner {
namespace {

struct RandomCorner {
  AxisLimits limits;
  Segment in, out;
  Corner corner;
  Eigen::VectorXd corner_point;
};

RandomCorner random_corner(std::mt19937_64& rng, int max_axes = 6) {
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 1 + static_cast<int>(u(rng) * max_axes);
  RandomCorner c;
  c.limits.max_velocity = Eigen::VectorXd(n);
  c.limits.max_acceleration = Eigen::VectorXd(n);
  Eigen::VectorXd a(n), b(n), d(n);
  for (int j = 0; j < n; ++j) {
    c.limits.max_velocity[j] = 0.5 + 4 * u(rng);
    c.limits.max_acceleration[j] = 2 + 40 * u(rng);
    a[j] = 2 * u(rng) - 1;
    d[j] = 2 * u(rng) - 1;
  }
  b = a + d * (0.05 + 2 * u(rng));
  Eigen::VectorXd e(n);
  const double kind = u(rng);
  for (int j = 0; j < n; ++j) e[j] = b[j] + (2 * u(rng) - 1) * (0.05 + 2 * u(rng));
  if (kind < 0.15) e = a;                                     // a reversal
  if (kind > 0.9) e = b + (b - a) * 0.5 + d * 1e-3 * u(rng);  // nearly collinear
  c.in.direction.resize(n);
  c.out.direction.resize(n);
  c.corner.accel_direction.resize(n);
  describe_segment(a, b, c.limits, c.in);
  describe_segment(b, e, c.limits, c.out);
  const double tolerance = u(rng) < 0.3 ? 0.01 : std::numeric_limits<double>::infinity();
  describe_corner(c.in, c.out, c.limits, tolerance, c.corner);
  c.corner_point = b;
  return c;
}

// Samples the traversal every `step` s: velocities and accelerations (analytic, and the second
// differences of the positions) against the limits, and the path's two ends.
void expect_within_limits(const RandomCorner& c, const GeometricBlend& blend,
                          const BlendKnots& knots, double velocity_scale, std::uint64_t seed) {
  const double duration = blend.duration(knots);
  ASSERT_TRUE(std::isfinite(duration)) << "seed " << seed;
  const int samples = 400;
  const double h = duration / samples;
  Eigen::VectorXd before(c.limits.axes()), here(c.limits.axes()), after(c.limits.axes());
  for (int i = 0; i <= samples; ++i) {
    const GeometricBlend::State s = blend.state_at(knots, i * h);
    for (Eigen::Index j = 0; j < c.limits.axes(); ++j) {
      ASSERT_LE(std::abs(blend.axis_velocity(s, j)),
                c.limits.max_velocity[j] * velocity_scale * (1 + 1e-9))
          << "seed " << seed << " axis " << j << " at " << i;
      ASSERT_LE(std::abs(blend.axis_acceleration(s, j)), c.limits.max_acceleration[j] * (1 + 1e-9))
          << "seed " << seed << " axis " << j << " at " << i;
    }
    if (i == 0 || i == samples) continue;
    blend.position(c.corner_point, blend.state_at(knots, (i - 1) * h), before);
    blend.position(c.corner_point, s, here);
    blend.position(c.corner_point, blend.state_at(knots, (i + 1) * h), after);
    const Eigen::VectorXd second = (after - 2 * here + before) / (h * h);
    for (Eigen::Index j = 0; j < c.limits.axes(); ++j) {
      // Rounding of positions of order 1 over h^2.
      ASSERT_LE(std::abs(second[j]), c.limits.max_acceleration[j] * (1 + 1e-6) + 1e-13 / (h * h))
          << "seed " << seed << " axis " << j << " at " << i;
    }
  }
  blend.position(c.corner_point, blend.state_at(knots, 0), here);
  EXPECT_LT((here - (c.corner_point - c.corner.leg * c.in.direction)).norm(), 1e-12);
  if (knots.last() == kBlendPieces) {
    blend.position(c.corner_point, blend.state_at(knots, duration), here);
    EXPECT_LT((here - (c.corner_point + c.corner.leg * c.out.direction)).norm(), 1e-12);
  }
}

TEST(GeometricBlend, TraversalsFromAnyFeasibleEntryKeepEveryLimit) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  int tested = 0;
  for (std::uint64_t seed = 1; seed <= 1500; ++seed) {
    const RandomCorner c = random_corner(rng);
    if (c.corner.leg == 0) continue;
    const GeometricBlend blend(c.in, c.corner, c.limits);
    const double scale = u(rng) < 0.5 ? 1.0 : 0.1 + 0.9 * u(rng);
    const KnotCaps caps{u(rng) < 0.5 ? std::numeric_limits<double>::infinity() : 10 * u(rng),
                        scale * scale};
    const double exit_bound = u(rng) < 0.2 ? 0.0 : 20 * u(rng);
    const double bound = blend.reach().entry_bound(caps, exit_bound);
    const double entry = u(rng) < 0.3 ? bound : bound * u(rng);
    const BlendKnots knots = blend.plan(entry, caps, exit_bound, blend.reach());
    EXPECT_EQ(knots.y[0], entry);
    EXPECT_LE(knots.y[kBlendPieces], exit_bound * (1 + 1e-12) + 1e-300) << "seed " << seed;
    expect_within_limits(c, blend, knots, scale, seed);
    if (HasFatalFailure()) return;
    ++tested;
  }
  EXPECT_GT(tested, 1000);
}

TEST(GeometricBlend, OnCornersOfUpTo32AxesTheReverseStepIsExactAndSafe) {
  // More axes, more lower bounds per piece: the envelopes still fit ConcavePolyline, and the
  // traversal from the bound keeps every limit.
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    const RandomCorner c = random_corner(rng, 32);
    if (c.corner.leg == 0) continue;
    const GeometricBlend blend(c.in, c.corner, c.limits);
    const BlendReach reach = blend.reach();
    EXPECT_TRUE(reach.exact()) << "seed " << seed;
    const KnotCaps caps{std::numeric_limits<double>::infinity(), 1};
    const double exit_bound = 20 * u(rng);
    const BlendKnots knots =
        blend.plan(reach.entry_bound(caps, exit_bound), caps, exit_bound, reach);
    EXPECT_LE(knots.y[kBlendPieces], exit_bound * (1 + 1e-12)) << "seed " << seed;
    expect_within_limits(c, blend, knots, 1, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(ConcavePolyline, WithMoreBreakpointsThanItKeepsItStaysBelowAndExactAtItsEnds) {
  // Random concave increasing functions of 1 to 12 pieces, as the reverse step adds them.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int inexact = 0;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const int pieces = 1 + static_cast<int>(u(rng) * 12);
    std::vector<double> starts{0}, values{u(rng)}, slopes;
    double slope = 1 + 10 * u(rng);
    for (int i = 0; i < pieces; ++i) {
      slopes.push_back(slope);
      if (i + 1 < pieces) {
        starts.push_back(starts.back() + 0.01 + u(rng));
        values.push_back(values.back() + slope * (starts.back() - starts[starts.size() - 2]));
        slope *= 0.1 + 0.85 * u(rng);  // decreasing slopes: concave
      }
    }
    auto exact = [&](double b) {
      std::size_t i = starts.size() - 1;
      while (i > 0 && b < starts[i]) --i;
      return values[i] + slopes[i] * (b - starts[i]);
    };
    ConcavePolyline line;
    for (std::size_t i = 0; i < starts.size(); ++i) line.add(starts[i], values[i]);
    line.end_with_slope(slopes.back());
    EXPECT_EQ(line.exact(), pieces <= ConcavePolyline::kPoints) << "seed " << seed;
    inexact += !line.exact();
    const double last = starts.back();
    double before = -1;
    for (int i = 0; i <= 400; ++i) {
      const double b = (last + 1) * i / 400;
      const double at = line.at(b);
      const double tolerance = 1e-12 * (1 + exact(b));
      EXPECT_LE(at, exact(b) + tolerance) << "seed " << seed << " at " << b;
      if (line.exact() || b >= last) {
        EXPECT_NEAR(at, exact(b), tolerance) << "seed " << seed;
      }
      EXPECT_GE(at, before) << "seed " << seed << " at " << b;  // increasing
      before = at;
    }
    EXPECT_NEAR(line.at(0), values[0], 1e-12) << "seed " << seed;
  }
  EXPECT_GT(inexact, 500);
}

TEST(GeometricBlend, AboveItsEntryBoundSomeBoundBreaks) {
  // The entry bound (BlendReach, in closed form) is the largest, the linear programs' value:
  // 1e-6 above it, the knots that brake hardest still end above the exit bound or break a
  // knot's cap or an acceleration limit.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const RandomCorner c = random_corner(rng);
    if (c.corner.leg == 0) continue;
    const GeometricBlend blend(c.in, c.corner, c.limits);
    const KnotCaps caps{std::numeric_limits<double>::infinity(), 1};
    const double exit_bound = 5 * u(rng);
    const double bound = blend.reach().entry_bound(caps, exit_bound);
    ASSERT_GT(bound, 0) << "seed " << seed;
    const double above = bound * (1 + 1e-6);
    const BlendKnots knots = blend.plan(above, caps, exit_bound, blend.reach());
    double vmax_ratio = 0;  // the knots' own path speed against the segments' V_max
    for (double y : knots.y) {
      vmax_ratio =
          std::max(vmax_ratio, std::sqrt(y) / std::min(c.in.max_velocity, c.out.max_velocity));
    }
    const bool above_exit = knots.y[kBlendPieces] > exit_bound * (1 + 1e-12);
    bool over_acceleration = false;
    const double duration = blend.duration(knots);
    for (int i = 0; i <= 2000 && !over_acceleration; ++i) {
      const GeometricBlend::State s = blend.state_at(knots, duration * i / 2000);
      for (Eigen::Index j = 0; j < c.limits.axes(); ++j)
        over_acceleration |=
            std::abs(blend.axis_acceleration(s, j)) > c.limits.max_acceleration[j] * (1 + 1e-12);
    }
    // A knot above its velocity cap: the interior caps are at least min(V_max,i, V_max,i+1)^2.
    const bool over_velocity = knots.y[0] > blend.reach().entry_bound(caps, 1e300) * (1 + 1e-12);
    EXPECT_TRUE(above_exit || over_acceleration || over_velocity || vmax_ratio > 1)
        << "seed " << seed << ": entry " << above << " above its bound " << bound;
  }
}

TEST(GeometricBlend, EntryBoundGrowsWithTheExitBound) {
  // What the sliding window's safety needs (lookahead.hpp): U is monotone in the bound at the end.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const RandomCorner c = random_corner(rng);
    const GeometricBlend blend(c.in, c.corner, c.limits);
    const KnotCaps caps{std::numeric_limits<double>::infinity(), 1};
    const double low = 10 * u(rng), high = low + 10 * u(rng);
    EXPECT_LE(blend.reach().entry_bound(caps, low), blend.reach().entry_bound(caps, high))
        << "seed " << seed;
  }
}

TEST(GeometricBlend, EqualKnotsAreThePapersParabola) {
  // y_0 = .. = y_M = v_t^2 with the leg l = c v_t^2: u-ddot = 0 and the acceleration is the
  // paper's A_t = dDR A_p throughout (eq. 4), the duration its t_m (eq. 5).
  std::mt19937_64 rng(4);
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    RandomCorner c = random_corner(rng);
    if (c.corner.dr_norm == 0) continue;
    const double speed = 0.3;
    c.corner.leg = transition_radius(c.corner, speed);
    const GeometricBlend blend(c.in, c.corner, c.limits);
    BlendKnots knots;
    for (double& y : knots.y) y = speed * speed;
    EXPECT_NEAR(blend.duration(knots), transition_duration(c.corner, speed),
                1e-12 * transition_duration(c.corner, speed));
    Eigen::VectorXd paper(c.limits.axes()), ours(c.limits.axes());
    for (int i = 0; i <= 10; ++i) {
      const double tau = blend.duration(knots) * i / 10;
      const GeometricBlend::State s = blend.state_at(knots, tau);
      for (Eigen::Index j = 0; j < c.limits.axes(); ++j) {
        EXPECT_NEAR(blend.axis_acceleration(s, j), c.corner.accel * c.corner.accel_direction[j],
                    1e-9 * c.corner.accel);
      }
      blend.position(c.corner_point, s, ours);
      transition_position(c.corner_point, c.in, c.corner, speed, tau, paper);
      EXPECT_LT((ours - paper).norm(), 1e-12) << "seed " << seed;
    }
  }
}

TEST(GeometricBlend, UnderAStopTheKnotsBrakeToRestAndStay) {
  // Caps of 0: the knots take the lowest value each piece allows; once at rest, they stay.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int rested_inside = 0;
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    const RandomCorner c = random_corner(rng);
    if (c.corner.leg == 0) continue;
    const GeometricBlend blend(c.in, c.corner, c.limits);
    const KnotCaps running{std::numeric_limits<double>::infinity(), 1};
    const double entry = blend.reach().entry_bound(running, 1e300) * u(rng);
    const BlendKnots knots = blend.plan(entry, KnotCaps{0, 0}, 0, blend.reach());
    for (int m = 1; m <= kBlendPieces; ++m) {
      ASSERT_LE(knots.y[m], std::max(knots.y[m - 1], entry)) << "seed " << seed;
      if (knots.y[m - 1] == 0 && m > 1) {
        ASSERT_EQ(knots.y[m], 0) << "seed " << seed;
      }
    }
    rested_inside += knots.last() < kBlendPieces;
    expect_within_limits(c, blend, knots, 1, seed);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(rested_inside, 10);
}

}  // namespace
}  // namespace mrtsltp::planner
