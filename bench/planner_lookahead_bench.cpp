// The adaptive look-ahead window against fixed ones on a dense path (a 6000-point 6-axis curve,
// the paper's limits, T = 1 ms), and denser versions of it: the whole plan, and the cost of one
// interpolation period (filling the window, then next_sample()) as a real-time caller sees it,
// with its worst case. The first period, from rest, fills the window and costs most; the counters
// report it apart.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/realtime.hpp"

namespace {

using namespace mrtsltp::planner;

const AxisLimits kPaperLimits{Eigen::VectorXd::Constant(6, 4.0),
                              Eigen::VectorXd::Constant(6, 30.0)};

Waypoints dense_curve(int points) {
  Waypoints w;
  for (int i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) / (points - 1);
    Eigen::VectorXd p(6);
    for (int j = 0; j < 6; ++j) p[j] = 0.8 * std::sin(2 * M_PI * (0.5 + 0.3 * j) * s + j);
    w.positions.push_back(p);
  }
  return w;
}

// The periods of a whole plan of the dense curve of `points` points.
void run_periods(benchmark::State& state, int points, int lookahead, Blend blend) {
  const Waypoints curve = dense_curve(points);
  PlannerOptions options;
  options.lookahead = lookahead;
  options.blend = blend;
  Eigen::VectorXd out(6);
  double first_us = 0, worst_us = 0, total_us = 0;
  std::int64_t samples = 0;
  int peak = 0;
  for (auto _ : state) {
    RealtimePlanner planner(kPaperLimits, options, curve.positions.front());
    WaypointSource source(curve);
    samples = 0;
    worst_us = 0;
    total_us = 0;
    PlannerStatus status;
    do {
      const auto start = std::chrono::steady_clock::now();
      fill_window(planner, source);
      status = planner.next_sample(out);
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
              .count();
      if (samples == 0) {
        first_us = us;
      } else {
        worst_us = std::max(worst_us, us);
      }
      total_us += us;
      ++samples;
    } while (status != PlannerStatus::Finished);
    peak = planner.window_peak();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["window_peak"] = peak;
  state.counters["first_period_us"] = first_us;
  state.counters["worst_later_period_us"] = worst_us;
  state.counters["mean_period_us"] = total_us / static_cast<double>(samples);
}

Blend blend_of(const benchmark::State& state) {
  return state.range(1) == 1 ? Blend::Paper : Blend::Geometric;
}

// state.range(0): the fixed k, or 0 for the adaptive window; state.range(1): 1 for the paper's
// blend, 0 for the geometric one (the default).
void BM_DenseCurve6000Periods(benchmark::State& state) {
  run_periods(state, 6000, static_cast<int>(state.range(0)), blend_of(state));
}
BENCHMARK(BM_DenseCurve6000Periods)
    ->ArgNames({"lookahead", "paper_blend"})
    ->ArgsProduct({{kAdaptiveLookahead, 100, 2000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// Denser versions of the same curve, adaptive: tens of segments per period at speed, and a window
// up to its memory cap (8192 segments) at 200 000 points. state.range(0): the points.
void BM_DenserCurvePeriods(benchmark::State& state) {
  run_periods(state, static_cast<int>(state.range(0)), kAdaptiveLookahead, blend_of(state));
}
BENCHMARK(BM_DenserCurvePeriods)
    ->ArgNames({"points", "paper_blend"})
    ->ArgsProduct({{20000, 60000, 200000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
