// How far the planner's durations are from time-optimal, as a reported figure: over a corpus of
// random sharp 6-axis polylines, the paper's cases (joint paths of robot/path.hpp) and dense
// curves, the planned duration against the phase-plane optimum of the path the trajectory actually
// followed (tests/planner/time_optimal.hpp, the tests' own reference: same limits, same corner
// deviations). Counters: median and max of the ratio, per family and over all. Run:
// build/bin/optimality_bench (README.md, "Performance").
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

// Planned duration / time-optimal duration on the same path.
double ratio(const Waypoints& path, const AxisLimits& limits) {
  PlannerOptions options;
  RealtimePlanner planner(limits, options, path.positions.front());
  WaypointSource source(path);
  std::vector<Eigen::VectorXd> samples;
  Eigen::VectorXd q(limits.axes());
  do {
    fill_window(planner, source);
    const PlannerStatus status = planner.next_sample(q);
    samples.push_back(q);
    if (status == PlannerStatus::Finished) break;
  } while (true);
  std::size_t end = samples.size() - 1;
  while (end > 0 && samples[end - 1] == samples.back()) --end;
  const double planned = static_cast<double>(end) * options.period;
  return planned / mrtsltp::planner::testing::time_optimal_duration(samples, limits.max_velocity,
                                                                    limits.max_acceleration, 1e-4);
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

void report(benchmark::State& state, const std::vector<Waypoints>& paths) {
  std::vector<double> ratios;
  for (auto _ : state) {
    ratios.clear();
    for (const Waypoints& path : paths) ratios.push_back(ratio(path, kPaperLimits));
  }
  std::sort(ratios.begin(), ratios.end());
  state.counters["paths"] = static_cast<double>(ratios.size());
  state.counters["ratio_median"] = ratios[ratios.size() / 2];
  state.counters["ratio_max"] = ratios.back();
}

void BM_TimeOptimalitySharpPolylines(benchmark::State& state) {
  report(state, sharp_polylines(20));
}
void BM_TimeOptimalityPaperCases(benchmark::State& state) { report(state, paper_cases()); }
void BM_TimeOptimalityDenseCurves(benchmark::State& state) { report(state, dense_curves()); }
BENCHMARK(BM_TimeOptimalitySharpPolylines)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TimeOptimalityPaperCases)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TimeOptimalityDenseCurves)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
