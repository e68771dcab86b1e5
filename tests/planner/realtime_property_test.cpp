// Property tests of the streaming planner (MRTSLTP): thousands of seeded random polylines, each
// checked for every invariant of docs/architecture.md by the independent checker
// (trajectory_check).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "command_case.hpp"
#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "planner_run.hpp"
#include "trajectory_check.hpp"

namespace mrtsltp::planner {
namespace {

using testing::check_trajectory;
using testing::CheckInput;
using testing::distinct_points;
using testing::run_planner;

// Uniform in [-1, 1]^n from the test's own generator (Eigen's Random() uses the global rand()).
Eigen::VectorXd random_vector(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) v[j] = u(rng);
  return v;
}

struct RandomCase {
  AxisLimits limits;
  PlannerOptions options;
  std::vector<Eigen::VectorXd> points;
  std::vector<double> feeds;
};

// Random polylines with the shapes that break planners: sharp corners, 180-degree reversals,
// repeated points, collinear and nearly collinear runs, tiny and long segments.
RandomCase random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  auto pick = [&](std::initializer_list<int> v) {
    return *(v.begin() + static_cast<int>(u(rng) * v.size()));
  };
  RandomCase c;
  const int n = pick({1, 2, 3, 6, 6, 7});
  c.limits.max_velocity = Eigen::VectorXd(n);
  c.limits.max_acceleration = Eigen::VectorXd(n);
  for (int j = 0; j < n; ++j) {
    c.limits.max_velocity[j] = 0.5 + 4 * u(rng);
    c.limits.max_acceleration[j] = 2 + 40 * u(rng);
  }
  c.options.lookahead = pick({kAdaptiveLookahead, 1, 2, 3, 5, 10, 100});
  c.options.period = pick({1, 1, 2}) * 1e-3;
  const int m = 2 + static_cast<int>(u(rng) * 30);
  Eigen::VectorXd q = random_vector(rng, n);
  c.points.push_back(q);
  c.feeds.push_back(0);
  const bool with_feeds = u(rng) < 0.4;
  for (int i = 1; i < m; ++i) {
    const double kind = u(rng);
    const Eigen::VectorXd& last = c.points.back();
    Eigen::VectorXd next;
    if (kind < 0.1 && c.points.size() >= 2) {
      next = c.points[c.points.size() - 2];  // 180-degree reversal
    } else if (kind < 0.2) {
      next = last;  // repeated point
    } else if (kind < 0.3 && c.points.size() >= 2) {
      next = last + (last - c.points[c.points.size() - 2]) * (0.1 + 2 * u(rng));  // collinear
    } else if (kind < 0.38 && c.points.size() >= 2) {
      next = last + (last - c.points[c.points.size() - 2]) * (0.3 + u(rng)) +
             random_vector(rng, n) * 1e-7;
    } else if (kind < 0.45) {
      next = last + random_vector(rng, n) * 1e-6;  // tiny segment
    } else {
      next = last + random_vector(rng, n) * (u(rng) < 0.8 ? 0.3 : 1.5);
    }
    c.points.push_back(next);
    c.feeds.push_back(with_feeds ? 0.05 + 3 * u(rng) : std::numeric_limits<double>::infinity());
  }
  if (distinct_points(c.points).size() < 2)
    c.points.push_back(c.points.back() + Eigen::VectorXd::Ones(n) * 0.1), c.feeds.push_back(1);
  if (!with_feeds) c.feeds.clear();
  return c;
}

void expect_valid(const RandomCase& c, const char* label, std::uint64_t seed) {
  const auto run = run_planner(c.limits, c.options, c.points, c.feeds);
  CheckInput in;
  in.polyline = distinct_points(c.points);
  in.max_velocity = c.limits.max_velocity;
  in.max_acceleration = c.limits.max_acceleration;
  in.period = c.options.period;
  in.corner_tolerance = c.options.corner_tolerance;
  const auto result = check_trajectory(in, run.samples);
  ASSERT_TRUE(result.failures.empty())
      << label << " seed " << seed << ": " << result.failures.front() << " (axes "
      << c.limits.axes() << ", points " << c.points.size() << ", k " << c.options.lookahead << ")";
  EXPECT_EQ(run.segments, static_cast<std::int64_t>(in.polyline.size()) - 1);
}

TEST(RealtimePlannerProperty, RandomPolylinesKeepEveryInvariant) {
  for (const Blend blend : testing::kBlends) {
    for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
      std::mt19937_64 rng(seed);
      RandomCase c = random_case(rng);
      c.options.blend = blend;
      expect_valid(c, blend_name(blend), seed);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(RealtimePlannerProperty, IncrementalReversePassIsBitIdenticalToTheFullOne) {
  for (std::uint64_t seed = 1; seed <= 600; ++seed) {
    std::mt19937_64 rng(seed * 31);
    RandomCase c = random_case(rng);
    c.options.blend = testing::kBlends[seed % 2];
    const auto incremental = run_planner(c.limits, c.options, c.points, c.feeds);
    c.options.incremental_reverse_pass = false;
    const auto full = run_planner(c.limits, c.options, c.points, c.feeds);
    ASSERT_EQ(incremental.samples.size(), full.samples.size()) << "seed " << seed;
    for (std::size_t k = 0; k < full.samples.size(); ++k) {
      ASSERT_EQ(incremental.samples[k], full.samples[k]) << "seed " << seed << " sample " << k;
    }
  }
}

TEST(RealtimePlannerProperty, CornerToleranceIsHonouredAtEveryCorner) {
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    std::mt19937_64 rng(seed * 7919);
    RandomCase c = random_case(rng);
    c.options.blend = testing::kBlends[seed % 2];
    c.options.corner_tolerance =
        std::pow(10.0, -1 - 4 * std::uniform_real_distribution<double>(0, 1)(rng));
    expect_valid(c, "tolerance", seed);
    if (HasFatalFailure()) return;
  }
}

TEST(RealtimePlannerProperty, SharpCornersWithSmallWindows) {
  // Zig-zags sharper than 90 degrees, where the paper's greedy reverse pass overestimates the
  // start speed of a sliding window (planner/src/lookahead.hpp); every window size from 1 to 6.
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    RandomCase c;
    c.limits = {Eigen::Vector2d(2, 3), Eigen::Vector2d(10, 20)};
    c.options.lookahead = 1 + static_cast<int>(seed % 6);
    c.options.blend = testing::kBlends[seed % 2];
    Eigen::Vector2d q(0, 0);
    c.points.push_back(q);
    for (int i = 0; i < 25; ++i) {
      q += Eigen::Vector2d((i % 2 ? -0.8 : 1.0) * (1 + 0.3 * u(rng)), 0.2 * u(rng) + 0.1);
      c.points.push_back(q);
    }
    expect_valid(c, "zigzag", seed);
    if (HasFatalFailure()) return;
  }
}

TEST(RealtimePlannerProperty, ManyAxesAndOneAxis) {
  for (int n : {1, 32}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      std::mt19937_64 rng(seed);
      RandomCase c;
      c.limits = {Eigen::VectorXd::Constant(n, 2.0), Eigen::VectorXd::Constant(n, 15.0)};
      c.options.lookahead = static_cast<int>(1 + seed % 12);
      c.options.blend = testing::kBlends[seed % 2];
      for (int i = 0; i < 15; ++i) c.points.push_back(random_vector(rng, n));
      expect_valid(c, n == 1 ? "one axis" : "32 axes", seed);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(RealtimePlannerProperty, HugeSegmentsWithLargeLimits) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    RandomCase c;
    c.limits = {Eigen::VectorXd::Constant(3, 500.0), Eigen::VectorXd::Constant(3, 4000.0)};
    for (int i = 0; i < 6; ++i) c.points.push_back(random_vector(rng, 3) * 1000);
    expect_valid(c, "huge", seed);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace mrtsltp::planner

namespace mrtsltp::planner {
namespace {

// Hands out at most one position whenever `ready` is set (the caller sets it every few samples).
class SlowProducer final : public PositionSource {
 public:
  explicit SlowProducer(const std::vector<Eigen::VectorXd>& points) : points_(points) {}
  bool exhausted() override { return next_ == points_.size(); }
  const Eigen::VectorXd* next(double& feed) override {
    if (!ready) return nullptr;
    ready = false;
    feed = std::numeric_limits<double>::infinity();
    return &points_[next_++];
  }
  bool ready = false;

 private:
  const std::vector<Eigen::VectorXd>& points_;
  std::size_t next_ = 1;
};

TEST(RealtimePlannerStreaming, PositionsArrivingWhileMovingKeepEveryInvariant) {
  // A producer slower than the robot: one position every few samples. The window then often ends
  // at the last known position; the planner must stay safe (stop there if need be), re-plan when
  // more arrives, report Starved while it waits, and still end exactly at the last position.
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 rng(seed);
    const int n = 3;
    const AxisLimits limits{Eigen::VectorXd::Constant(n, 2.0), Eigen::VectorXd::Constant(n, 20.0)};
    PlannerOptions options;
    // Fixed windows of 1 to 8 and the adaptive one, with each blend (seeds 1-200 and 201-400).
    options.lookahead = seed % 9 == 0 ? kAdaptiveLookahead : 1 + static_cast<int>(seed % 8);
    options.blend = testing::kBlends[seed > 200 ? 1 : 0];
    std::vector<Eigen::VectorXd> points{random_vector(rng, n)};
    for (int i = 0; i < 20; ++i) points.push_back(points.back() + 0.2 * random_vector(rng, n));
    RealtimePlanner planner(limits, options, points.front());
    const int every = seed % 5 == 0 ? 500 : 1 + static_cast<int>(seed % 40);
    SlowProducer producer(points);
    std::vector<Eigen::VectorXd> samples;
    Eigen::VectorXd q(n);
    bool starved = false;
    for (int k = 0; k < 1'000'000; ++k) {
      producer.ready = k % every == 0;
      fill_window(planner, producer);
      const PlannerStatus status = planner.next_sample(q);
      samples.push_back(q);
      starved |= status == PlannerStatus::Starved;
      if (status == PlannerStatus::Finished) break;
    }
    testing::CheckInput in;
    in.polyline = points;
    in.max_velocity = limits.max_velocity;
    in.max_acceleration = limits.max_acceleration;
    const auto result = testing::check_trajectory(in, samples);
    ASSERT_TRUE(result.failures.empty()) << "seed " << seed << ": " << result.failures.front();
    if (every == 500) {
      EXPECT_TRUE(starved) << "seed " << seed << ": a slow producer must starve the planner";
    }
  }
}

TEST(RealtimePlannerStreaming, MemoryIsBoundedByTheWindow) {
  const AxisLimits limits{Eigen::VectorXd::Constant(2, 1.0), Eigen::VectorXd::Constant(2, 10.0)};
  PlannerOptions options;
  options.lookahead = 4;
  RealtimePlanner planner(limits, options, Eigen::Vector2d(0, 0));
  int accepted = 0;
  while (planner.can_append()) {
    ++accepted;
    planner.append(Eigen::Vector2d(accepted, accepted % 2));
  }
  EXPECT_EQ(accepted, options.lookahead + 1);  // the window of k and the next segment to enter it
  EXPECT_THROW(planner.append(Eigen::Vector2d(9, 9)), std::logic_error);
}

TEST(RealtimePlannerStreaming, BadInputIsRejectedWithAClearError) {
  const AxisLimits limits{Eigen::VectorXd::Constant(2, 1.0), Eigen::VectorXd::Constant(2, 10.0)};
  RealtimePlanner planner(limits, PlannerOptions{}, Eigen::Vector2d(0, 0));
  EXPECT_THROW(planner.append(Eigen::Vector3d(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(planner.append(Eigen::Vector2d(NAN, 1)), std::invalid_argument);
  EXPECT_THROW(planner.append(Eigen::Vector2d(1, 1), 0.0), std::invalid_argument);
  EXPECT_THROW(planner.append(Eigen::Vector2d(1, 1), NAN), std::invalid_argument);
  PlannerOptions bad;
  bad.lookahead = -1;
  EXPECT_THROW(RealtimePlanner(limits, bad, Eigen::Vector2d(0, 0)), std::invalid_argument);
  bad = PlannerOptions{};
  bad.max_lookahead = 1;
  EXPECT_THROW(RealtimePlanner(limits, bad, Eigen::Vector2d(0, 0)), std::invalid_argument);
  bad = PlannerOptions{};
  bad.period = 0;
  EXPECT_THROW(RealtimePlanner(limits, bad, Eigen::Vector2d(0, 0)), std::invalid_argument);
  const AxisLimits zero{Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)};
  EXPECT_THROW(RealtimePlanner(zero, PlannerOptions{}, Eigen::Vector2d(0, 0)),
               std::invalid_argument);
  const AxisLimits nan{Eigen::Vector2d(1, 1), Eigen::Vector2d(1, NAN)};
  EXPECT_THROW(RealtimePlanner(nan, PlannerOptions{}, Eigen::Vector2d(0, 0)),
               std::invalid_argument);
}

TEST(RealtimePlannerTiming, SingleSegmentTakesTheTimeOptimalDuration) {
  // From rest to rest along one segment the optimum is the trapezoid L / V + V / A (or the
  // triangle 2 sqrt(L / A)); the samples reach the end within one period of it.
  for (double length : {0.05, 0.5, 3.0}) {
    const AxisLimits limits{Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(8.0, 4.0)};
    const Eigen::Vector2d end(0.6 * length, 0.8 * length);
    const double v = std::min(1.0 / 0.6, 2.0 / 0.8), a = std::min(8.0 / 0.6, 4.0 / 0.8);
    const double optimal = length >= v * v / a ? length / v + v / a : 2 * std::sqrt(length / a);
    const auto run = testing::run_planner(limits, PlannerOptions{}, {Eigen::Vector2d(0, 0), end});
    std::size_t first_at_end = 0;
    while (run.samples[first_at_end] != end) ++first_at_end;
    EXPECT_GE(first_at_end * 1e-3, optimal - 1e-9) << length;
    EXPECT_LE(first_at_end * 1e-3, optimal + 1e-3 + 1e-9) << length;
  }
}

TEST(RealtimePlannerTiming, CollinearPointsDoNotSlowTheMotion) {
  // Splitting a segment into collinear pieces must give the same duration (no transitions).
  const AxisLimits limits{Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(5, 5, 5)};
  std::vector<Eigen::VectorXd> split;
  for (int i = 0; i <= 50; ++i)
    split.push_back(Eigen::Vector3d(1, 2, -1) * (i / 50.0) * (i / 50.0));
  const auto one = testing::run_planner(limits, PlannerOptions{}, {split.front(), split.back()});
  const auto many = testing::run_planner(limits, PlannerOptions{}, split);
  EXPECT_NEAR(static_cast<double>(many.samples.size()), static_cast<double>(one.samples.size()),
              1.0);
}

}  // namespace
}  // namespace mrtsltp::planner

namespace mrtsltp::planner {
namespace {

TEST(RealtimePlannerEnd, EndsExactlyAtTheLastPositionEvenWhenItRepeatsThePreviousOne) {
  const AxisLimits limits{Eigen::VectorXd::Constant(2, 1.0), Eigen::VectorXd::Constant(2, 10.0)};
  const Eigen::Vector2d near_end(1 + 1e-14, 1);  // within the repeat tolerance of (1, 1)
  const auto run = testing::run_planner(limits, PlannerOptions{},
                                        {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), near_end});
  EXPECT_EQ(run.segments, 1);
  EXPECT_EQ(run.samples.back(), near_end);
  EXPECT_EQ(run.samples[run.samples.size() - 2], near_end);
}

TEST(RealtimeProperty, PlanFuzzerFindingPerAxisLimitsShortSharpSegments) {
  // The plan_fuzzer's finding (its input: tests/fuzz/corpus/plan/finding-acceleration-per-axis):
  // widely different per-axis limits and 16 points within 0.0013 rad. With k = 2 the reverse pass
  // let segment 9 brake exactly over its length into a corner where 1 - 2 A c is rounding, and the
  // forward step's lower bound (x - D) / beta made the corner speed 1/64 instead of at most its
  // cap 0.0029: axis 3 jumped by 311 rad/s^2 against A_max = 4 (lookahead.cpp, forward_bound).
  const AxisLimits limits{Eigen::Vector4d(12.8, 1.55, 1.65, 0.05),
                          Eigen::Vector4d(128, 128, 4, 58.5)};
  const double rows[][4] = {{0.00126, 0.00126, 0.00126, 0.00126},
                            {0.00127, -0.00125, 0.00127, 0.00127},
                            {0.00127, 0.00127, 0.00127, 0.00127},
                            {0.00127, 0.00127, -0.0006500000000000001, 0.00127},
                            {0.00127, 0.00127, 0.00127, 0.00127},
                            {0.00127, 0.00127, 0.00127, 0.00127},
                            {-0.00107, -0.0012000000000000001, 0.00027, -0.0012000000000000001},
                            {0.001, 0.001, -0.0008200000000000001, -0.0012000000000000001},
                            {0.001, 0.00127, 0.00127, 0.00127},
                            {0.00127, 0.00127, 0.00127, 0.00127},
                            {-0.00013000000000000002, -0.00027, -2e-04, -0.00016},
                            {-0.00031, -0.00013000000000000002, -0.0008300000000000001, -8e-05},
                            {-0.00019, -0.0008300000000000001, -0.0008300000000000001, 0.00127},
                            {0.00127, 0.00127, 0.00127, 0.00127},
                            {-0.0006500000000000001, 0.00127, 0.00127, 0.00127},
                            {0.00127, 0.00127, 0.00127, 0.00127}};
  std::vector<Eigen::VectorXd> points;
  for (const auto& row : rows) points.push_back(Eigen::Vector4d(row[0], row[1], row[2], row[3]));
  for (const int k : {1, 2, 3, 8, kAdaptiveLookahead}) {
    for (const double period : {0.001, 0.002}) {
      PlannerOptions options;
      options.lookahead = k;
      options.period = period;
      const auto run = run_planner(limits, options, points);
      const auto result = testing::check_run(limits, options, points, run);
      ASSERT_TRUE(result.failures.empty())
          << "k " << k << ", T " << period << ": " << result.failures.front();
    }
  }
}

}  // namespace
}  // namespace mrtsltp::planner
