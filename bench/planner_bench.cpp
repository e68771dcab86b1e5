// Planner benchmarks (issue: planner core). Goals on the 2-core machine: one full MSLTP re-plan
// of a k = 100 window with 6 axes <= 5 us (median); planning and sampling a 1000-point dense
// 6-axis curve end to end <= 2 ms. Run: build/bin/planner_bench (see README.md, "Performance").
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "lookahead.hpp"
#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "segment.hpp"
#include "transition.hpp"

namespace {

using namespace mrtsltp::planner;

const AxisLimits kPaperLimits{Eigen::VectorXd::Constant(6, 4.0),
                              Eigen::VectorXd::Constant(6, 30.0)};

// A dense smooth 6-axis curve: each joint a sinusoid of its own frequency and phase, 1000 points.
std::vector<Eigen::VectorXd> dense_curve(int points) {
  std::vector<Eigen::VectorXd> q;
  for (int i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) / (points - 1);
    Eigen::VectorXd p(6);
    for (int j = 0; j < 6; ++j) p[j] = 0.8 * std::sin(2 * M_PI * (0.5 + 0.3 * j) * s + j);
    q.push_back(p);
  }
  return q;
}

std::vector<Eigen::VectorXd> random_polyline(int points) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::VectorXd> q;
  for (int i = 0; i < points; ++i) {
    Eigen::VectorXd p(6);
    for (int j = 0; j < 6; ++j) p[j] = u(rng);
    q.push_back(p);
  }
  return q;
}

// The window the streaming planner hands to MSLTP: segment and corner data for k segments.
std::vector<WindowSegment> window_of(const std::vector<Eigen::VectorXd>& q) {
  const int k = static_cast<int>(q.size()) - 1;
  std::vector<Segment> segs(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) {
    segs[i].direction.resize(6);
    describe_segment(q[i], q[i + 1], kPaperLimits, segs[i]);
  }
  std::vector<WindowSegment> w(static_cast<std::size_t>(k));
  Corner c;
  c.accel_direction.resize(6);
  for (int i = 0; i < k; ++i) {
    w[i].length = segs[i].length;
    w[i].accel = segs[i].max_acceleration;
    if (i + 1 < k) {
      describe_corner(segs[i], segs[i + 1], kPaperLimits, std::numeric_limits<double>::infinity(),
                      c);
      const double v = std::min(segs[i].max_velocity, segs[i + 1].max_velocity);
      w[i].end_radius_per_speed_sq = c.radius_per_speed_sq;
      w[i].end_speed_sq_cap = std::min(c.geometric_speed_sq_cap, v * v);
    }
  }
  return w;
}

// (a) One MSLTP re-plan of a k = 100 window (reverse pass and forward planning of all corners),
// from the cached segment data, as the streaming planner does once per segment.
void BM_MsltpReplanWindow100(benchmark::State& state) {
  const auto w = window_of(random_polyline(101));
  std::vector<double> speeds(w.size());
  for (auto _ : state) {
    plan_window(w.data(), static_cast<int>(w.size()), 0.5, 0.0, speeds.data());
    benchmark::DoNotOptimize(speeds.data());
  }
}
BENCHMARK(BM_MsltpReplanWindow100);

// (a') The same from raw positions: geometry of 100 segments and 99 corners (eq. 1-3, 2.2-2.3),
// then the re-plan. The streaming planner computes the geometry once per appended position.
void BM_MsltpWindow100FromPositions(benchmark::State& state) {
  const auto q = random_polyline(101);
  std::vector<double> speeds(100);
  for (auto _ : state) {
    const auto w = window_of(q);
    plan_window(w.data(), static_cast<int>(w.size()), 0.0, 0.0, speeds.data());
    benchmark::DoNotOptimize(speeds.data());
  }
}
BENCHMARK(BM_MsltpWindow100FromPositions);

// (b) Planning and sampling a 1000-point dense 6-axis curve end to end with MRTSLTP (the default
// adaptive window, T = 1 ms, the paper's limits), with each blend: every position appended, every
// sample produced.
void BM_Mrtsltp1000PointDenseCurve(benchmark::State& state, Blend blend) {
  const Waypoints curve{dense_curve(1000), {}, {}};
  PlannerOptions options;
  options.blend = blend;
  Eigen::VectorXd out(6);
  std::int64_t samples = 0;
  for (auto _ : state) {
    RealtimePlanner planner(kPaperLimits, options, curve.positions.front());
    WaypointSource source(curve);
    samples = 0;
    while (true) {
      fill_window(planner, source);
      ++samples;
      if (planner.next_sample(out) == PlannerStatus::Finished) break;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK_CAPTURE(BM_Mrtsltp1000PointDenseCurve, geometric, Blend::Geometric)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Mrtsltp1000PointDenseCurve, paper, Blend::Paper)
    ->Unit(benchmark::kMillisecond);

}  // namespace
