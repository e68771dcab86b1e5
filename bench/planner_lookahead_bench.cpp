// The adaptive look-ahead window against fixed ones on a dense path (a 6000-point 6-axis curve,
// the paper's limits, T = 1 ms): the whole plan, and the cost of one interpolation period (filling
// the window, then next_sample()) as a real-time caller sees it, with its worst case. The first
// period, from rest, fills the window and costs most; the counters report it apart.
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

// state.range(0): the fixed k, or 0 for the adaptive window; state.range(1): 1 for the paper's
// blend, 0 for the geometric one (the default).
void BM_DenseCurve6000Periods(benchmark::State& state) {
  static const Waypoints curve = dense_curve(6000);
  PlannerOptions options;
  options.lookahead = static_cast<int>(state.range(0));
  options.blend = state.range(1) == 1 ? Blend::Paper : Blend::Geometric;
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
BENCHMARK(BM_DenseCurve6000Periods)
    ->ArgNames({"lookahead", "paper_blend"})
    ->ArgsProduct({{kAdaptiveLookahead, 100, 2000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
