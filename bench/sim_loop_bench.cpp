// The whole simulated loop of one scenario (planner, controller, EtherCAT drives with their servo
// loops, MuJoCo physics, recording; no rendering) against MuJoCo's own stepping of the same model
// at the same rate (issue 12 item 8: >= 60x real time at the default 2 kHz, the harness adding at
// most 25 % to plain mj_step). The argument is the drives' inner rate, which is the physics rate.
// realtime_factor is simulated seconds per second of CPU time (the machine is shared): for the
// loop, the CPU time of its cycles (RunRecord::cpu_s; loading the model and starting the bus are
// not the loop), for mj_step the benchmark's own CPU time.
// Run: build/bin/sim_bench --benchmark_filter='Loop|MujocoStep'
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>

#include <string>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/plant/robot.hpp"

namespace {

using namespace mrtsltp;

sim::Scenario paper_line_scenario(sim::PlantPreset preset, double loop_rate_hz) {
  sim::Scenario scenario;
  scenario.model_file = std::string(MRTSLTP_MODELS_DIR) + "/robot6.xml";
  scenario.limits = {Eigen::VectorXd::Constant(6, 4.0), Eigen::VectorXd::Constant(6, 30.0)};
  scenario.planner.filter_taps = 50;
  scenario.plant = sim::plant_preset(preset);
  scenario.drive.servo.loop_rate_hz = loop_rate_hz;
  return scenario;
}

void simulated_loop(benchmark::State& state, sim::PlantPreset preset) {
  const sim::Scenario scenario = paper_line_scenario(preset, static_cast<double>(state.range(0)));
  const planner::Waypoints input = robot::paper_joint_path("5.2-line");
  double simulated = 0, cpu = 0;
  for (auto _ : state) {
    const sim::RunRecord r = sim::simulate(scenario, input);
    if (r.end != sim::RunEnd::Finished) state.SkipWithError("the run did not finish");
    simulated += static_cast<double>(r.t.size()) * scenario.planner.options.period;
    cpu += r.cpu_s;
    state.SetIterationTime(r.cpu_s);
    benchmark::DoNotOptimize(r.actual.data());
  }
  state.counters["realtime_factor"] = simulated / cpu;
}

void BM_SimulatedLoopPaperLine(benchmark::State& state) {
  simulated_loop(state, sim::PlantPreset::Loaded);
}
void BM_SimulatedLoopPaperLineBench(benchmark::State& state) {
  simulated_loop(state, sim::PlantPreset::PaperBench);
}

// MuJoCo alone: the same model with the same plant, timestep and integrator, the arm held at the
// 5.2 line's start by constant motor torques (on the loaded arm its gravity through the reducers;
// the bench's bare rotors carry none); mj_step only,
// one simulated second per iteration. Without contacts and away from the joint limits a step
// costs the same whether the arm moves or not.
void mujoco_step(benchmark::State& state, sim::PlantPreset preset) {
  const sim::Scenario scenario = paper_line_scenario(preset, static_cast<double>(state.range(0)));
  const int substeps = static_cast<int>(state.range(0) / 1000);
  sim::Robot robot(scenario.model_file, scenario.plant, substeps);
  robot.set_joint_positions(robot::Vector6d(robot::paper_joint_path("5.2-line").positions.front()));
  mjModel* m = mj_copyModel(nullptr, robot.model());
  mjData* d = mj_copyData(nullptr, m, robot.data());
  for (int i = 0; i < sim::Robot::kJoints && scenario.plant.loaded(); ++i) {
    const std::string n = std::to_string(i + 1);
    const int link = mj_name2id(m, mjOBJ_JOINT, ("j" + n).c_str());
    d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, ("act" + n).c_str())] = d->qfrc_bias[m->jnt_dofadr[link]];
  }
  const int steps = 1000 * substeps;
  for (auto _ : state) {
    for (int s = 0; s < steps; ++s) mj_step(m, d);
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  mj_deleteData(d);
  mj_deleteModel(m);
}

void BM_MujocoStep(benchmark::State& state) { mujoco_step(state, sim::PlantPreset::Loaded); }
void BM_MujocoStepBench(benchmark::State& state) {
  mujoco_step(state, sim::PlantPreset::PaperBench);
}

// Manual time: the loop's CPU time (RunRecord::cpu_s).
BENCHMARK(BM_SimulatedLoopPaperLine)
    ->Arg(2000)
    ->Arg(4000)
    ->Arg(8000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MujocoStep)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatedLoopPaperLineBench)
    ->Arg(2000)
    ->Arg(4000)
    ->Arg(8000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MujocoStepBench)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond);

}  // namespace
