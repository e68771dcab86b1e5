// The whole simulated loop of one scenario (planner, controller, EtherCAT drives, MuJoCo physics,
// recording; no rendering): goal >= 100 times faster than real time on the 2-core machine.
// Run: build/bin/sim_bench --benchmark_filter=Loop
#include <benchmark/benchmark.h>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/control/simulation.hpp"

namespace {

void BM_SimulatedLoopPaperLine(benchmark::State& state) {
  using namespace mrtsltp;
  sim::Scenario scenario;
  scenario.model_file = std::string(MRTSLTP_MODELS_DIR) + "/robot6.xml";
  scenario.limits = {Eigen::VectorXd::Constant(6, 4.0), Eigen::VectorXd::Constant(6, 30.0)};
  scenario.planner.filter_taps = 50;
  const planner::Waypoints input = robot::paper_joint_path("5.2-line");
  double simulated = 0, wall = 0;
  for (auto _ : state) {
    const sim::RunRecord r = sim::simulate(scenario, input);
    simulated += r.t.size() * scenario.planner.options.period;
    wall += r.wall_s;
    benchmark::DoNotOptimize(r.actual.data());
  }
  state.counters["realtime_factor"] = simulated / wall;
  state.counters["cycles"] = benchmark::Counter(simulated / 1e-3, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatedLoopPaperLine)->Unit(benchmark::kMillisecond);

}  // namespace
