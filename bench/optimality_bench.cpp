// How far the planner's durations are from time-optimal, as a reported figure: over a corpus of
// random sharp 6-axis polylines, the paper's cases (joint paths of robot/path.hpp) and dense
// curves, the planned duration against the phase-plane optimum (tests/planner/time_optimal.hpp,
// the tests' own reference, same limits) of
//   - ratio_*: the exact path the trajectory followed, each corner's transition as the planner
//     traced it (same corner deviation at every corner);
//   - at_max_dev_*: the same polyline with every corner's transition as wide as the largest
//     corner deviation of the run allows (as a time-optimal path follower given that deviation
//     would blend every corner; the planner's constant-speed transitions are narrower at the
//     corners it takes slowly).
// Counters: median and max per family, and deviation_max_mrad: the largest corner deviation of
// any of its runs (the widened optimum of that run uses its own). The families run at the default
// options (no corner tolerance: the paper's L_s <= L_i / 2 alone bounds each corner), each with
// the geometric blend (the default) and the paper's (/paper);
// .../CornerTolerance/MRAD plans the same with PlannerOptions::corner_tolerance = MRAD / 1000 rad,
// as a user bounding the path's deviation would. Run: build/bin/optimality_bench (README.md,
// "Performance").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/robot/path.hpp"
#include "time_optimal.hpp"

namespace {

using namespace mrtsltp::planner;

const AxisLimits kPaperLimits{Eigen::VectorXd::Constant(6, 4.0),
                              Eigen::VectorXd::Constant(6, 30.0)};

using mrtsltp::planner::testing::time_optimal_duration;

struct Ratios {
  double same_path;      // planned / time-optimal on the path the planner followed
  double max_deviation;  // planned / time-optimal with every corner as wide as its largest one
  double deviation;      // that largest corner deviation, rad
};

Ratios ratios(const Waypoints& path, const AxisLimits& limits, const PlannerOptions& options) {
  const auto run = mrtsltp::planner::testing::plan_and_trace(limits, options, path.positions);
  const double deviation = mrtsltp::planner::testing::max_corner_deviation(run.path);
  const auto& v = limits.max_velocity;
  const auto& a = limits.max_acceleration;
  return {run.duration / time_optimal_duration(run.path, v, a, 1e-4),
          run.duration / time_optimal_duration(
                             mrtsltp::planner::testing::widened(run.path, deviation), v, a, 1e-4),
          deviation};
}

std::vector<Waypoints> sharp_polylines(int count) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Waypoints> paths;
  for (int trial = 0; trial < count; ++trial) {
    Waypoints w;
    w.positions.push_back(Eigen::VectorXd::Zero(6));
    for (int i = 0; i < 12; ++i) {
      Eigen::VectorXd p = w.positions.back();
      for (int j = 0; j < 6; ++j) p[j] += 0.8 * u(rng);
      w.positions.push_back(p);
    }
    paths.push_back(w);
  }
  return paths;
}

std::vector<Waypoints> dense_curves() {
  std::vector<Waypoints> paths;
  for (const int n : {1000, 3000, 6000}) {
    Waypoints w;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd p(6);
      for (int j = 0; j < 6; ++j)
        p[j] = 0.8 * std::sin(2 * M_PI * (0.5 + 0.3 * j) * i / (n - 1.0) + j);
      w.positions.push_back(p);
    }
    paths.push_back(w);
  }
  return paths;
}

std::vector<Waypoints> paper_cases() {
  std::vector<Waypoints> paths;
  // The positions alone: the reference knows the axes' limits, not the cases' feeds.
  for (const std::string& name : mrtsltp::robot::paper_case_names())
    paths.push_back(Waypoints{mrtsltp::robot::paper_joint_path(name).positions, {}, {}});
  return paths;
}

void report(benchmark::State& state, const std::vector<Waypoints>& paths,
            const PlannerOptions& options) {
  std::vector<double> same, wide;
  double largest_deviation = 0;
  for (auto _ : state) {
    same.clear();
    wide.clear();
    for (const Waypoints& path : paths) {
      const Ratios r = ratios(path, kPaperLimits, options);
      same.push_back(r.same_path);
      wide.push_back(r.max_deviation);
      largest_deviation = std::max(largest_deviation, r.deviation);
    }
  }
  std::sort(same.begin(), same.end());
  std::sort(wide.begin(), wide.end());
  state.counters["paths"] = static_cast<double>(same.size());
  state.counters["ratio_median"] = same[same.size() / 2];
  state.counters["ratio_max"] = same.back();
  state.counters["at_max_dev_median"] = wide[wide.size() / 2];
  state.counters["at_max_dev_max"] = wide.back();
  state.counters["deviation_max_mrad"] = 1000 * largest_deviation;
}

PlannerOptions with_blend(Blend blend) {
  PlannerOptions options;
  options.blend = blend;
  return options;
}

void BM_TimeOptimalitySharpPolylines(benchmark::State& state, Blend blend) {
  report(state, sharp_polylines(20), with_blend(blend));
}
void BM_TimeOptimalityPaperCases(benchmark::State& state, Blend blend) {
  report(state, paper_cases(), with_blend(blend));
}
void BM_TimeOptimalityDenseCurves(benchmark::State& state, Blend blend) {
  report(state, dense_curves(), with_blend(blend));
}
void BM_TimeOptimalitySharpPolylinesCornerTolerance(benchmark::State& state, Blend blend) {
  PlannerOptions options = with_blend(blend);
  options.corner_tolerance = static_cast<double>(state.range(0)) / 1000;
  report(state, sharp_polylines(20), options);
}
// Each family with the geometric blend and with the paper's (the default).
void once_in_seconds(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kSecond)->Iterations(1);
}
void at_each_tolerance(benchmark::internal::Benchmark* b) {
  b->ArgName("CornerTolerance")->Arg(10)->Arg(30)->Arg(100);
  once_in_seconds(b);
}
#define MRTSLTP_OPTIMALITY(family, arguments)                               \
  BENCHMARK_CAPTURE(family, geometric, Blend::Geometric)->Apply(arguments); \
  BENCHMARK_CAPTURE(family, paper, Blend::Paper)->Apply(arguments)
MRTSLTP_OPTIMALITY(BM_TimeOptimalitySharpPolylines, once_in_seconds);
MRTSLTP_OPTIMALITY(BM_TimeOptimalityPaperCases, once_in_seconds);
MRTSLTP_OPTIMALITY(BM_TimeOptimalityDenseCurves, once_in_seconds);
MRTSLTP_OPTIMALITY(BM_TimeOptimalitySharpPolylinesCornerTolerance, at_each_tolerance);
#undef MRTSLTP_OPTIMALITY

}  // namespace
