// The whole simulated loop of one scenario (planner, controller, EtherCAT drives with their servo
// loops, MuJoCo physics, recording; no rendering) against MuJoCo's own stepping of the same model
// at the same rate (issue 12 item 8: >= 60x real time at the default 2 kHz, the harness adding at
// most 25 % to plain mj_step). The argument is the drives' inner rate, which is the physics rate.
// Both report CPU time (the calling thread's: the machine is shared) per simulated second, so that
// their Time columns compare directly and realtime_factor = 1 s / Time: for the loop the CPU time
// of its cycles (RunRecord::cpu_s; loading the model and starting the bus are not the loop), for
// MuJoCo that of the mj_step calls. With --benchmark_repetitions=N the _min row is the repetition
// least disturbed by the other work on the machine.
// Run: build/bin/sim_bench --benchmark_filter='Loop|MujocoStep|Overhead'
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "mrtsltp/sim/plant/robot.hpp"

namespace {

using namespace mrtsltp;

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Iterations per second of the (manual) time: simulated seconds per CPU second.
void realtime_factor(benchmark::State& state) {
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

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
  for (auto _ : state) {
    const sim::RunRecord r = sim::simulate(scenario, input);
    if (r.end != sim::RunEnd::Finished) state.SkipWithError("the run did not finish");
    const double simulated = static_cast<double>(r.t.size()) * scenario.planner.options.period;
    state.SetIterationTime(r.cpu_s / simulated);
    benchmark::DoNotOptimize(r.actual.data());
  }
  realtime_factor(state);
}

void BM_SimulatedLoopPaperLine(benchmark::State& state) {
  simulated_loop(state, sim::PlantPreset::Loaded);
}
void BM_SimulatedLoopPaperLineBench(benchmark::State& state) {
  simulated_loop(state, sim::PlantPreset::PaperBench);
}

// MuJoCo alone: the same model with the same plant, timestep and integrator, making the same
// motion: mj_step is driven from the 5.2 line's start by the torques the drives applied in a
// recorded run of the loop, per cycle, plus a stiff PD (20 Hz on each drive's inertia) on the
// recorded motor positions so that the arm stays on the run's path (the friction constraints' and
// solver's work depends on the motion). Its few operations per joint and step are counted as
// MuJoCo's: the harness's overhead is, if anything, understated.
class MujocoReplay {
 public:
  MujocoReplay(const sim::Scenario& scenario, const planner::Waypoints& input,
               const sim::RunRecord& run)
      : run_(run),
        substeps_(static_cast<int>(std::lround(scenario.drive.servo.loop_rate_hz / 1000))),
        period_(scenario.planner.options.period) {
    sim::Robot robot(scenario.model_file, scenario.plant, substeps_);
    robot.set_joint_positions(robot::Vector6d(input.positions.front()));
    m_ = mj_copyModel(nullptr, robot.model());
    start_ = mj_copyData(nullptr, m_, robot.data());
    d_ = mj_makeData(m_);
    for (int i = 0; i < sim::Robot::kJoints; ++i) {
      const std::string n = std::to_string(i + 1);
      const int motor = mj_name2id(m_, mjOBJ_JOINT, ("m" + n).c_str());
      const auto a = static_cast<std::size_t>(i);
      qpos_[a] = m_->jnt_qposadr[motor];
      dof_[a] = m_->jnt_dofadr[motor];
      actuator_[a] = mj_name2id(m_, mjOBJ_ACTUATOR, ("act" + n).c_str());
      const double w = 2 * 3.14159265358979323846 * 20.0;
      kp_[a] = robot.drive_inertia(i) * w * w;
      kd_[a] = robot.drive_inertia(i) * 2 * w;
    }
  }
  MujocoReplay(const MujocoReplay&) = delete;
  MujocoReplay& operator=(const MujocoReplay&) = delete;
  ~MujocoReplay() {
    mj_deleteData(d_);
    mj_deleteData(start_);
    mj_deleteModel(m_);
  }

  // The CPU time of the mj_step calls per simulated second.
  double cpu_s_per_simulated_s() {
    mj_copyData(d_, m_, start_);
    const std::size_t cycles = run_.t.size() - 1;
    const double begin = thread_cpu_s();
    for (std::size_t k = 0; k < cycles; ++k) {
      for (int s = 0; s < substeps_; ++s) {
        for (std::size_t i = 0; i < sim::Robot::kJoints; ++i) {
          const auto j = static_cast<Eigen::Index>(i);
          const double target = run_.actual[k + 1](j);
          const double v = (target - run_.actual[k](j)) / period_;
          d_->ctrl[actuator_[i]] = run_.torque[k](j) + kp_[i] * (target - d_->qpos[qpos_[i]]) +
                                   kd_[i] * (v - d_->qvel[dof_[i]]);
        }
        mj_step(m_, d_);
      }
    }
    const double cpu = thread_cpu_s() - begin;
    benchmark::DoNotOptimize(d_->qpos[0]);
    return cpu / (static_cast<double>(cycles) * period_);
  }

 private:
  const sim::RunRecord& run_;
  int substeps_;
  double period_;
  mjModel* m_ = nullptr;
  mjData* start_ = nullptr;
  mjData* d_ = nullptr;
  std::array<int, sim::Robot::kJoints> qpos_{}, dof_{}, actuator_{};
  std::array<double, sim::Robot::kJoints> kp_{}, kd_{};
};

void mujoco_step(benchmark::State& state, sim::PlantPreset preset) {
  const sim::Scenario scenario = paper_line_scenario(preset, static_cast<double>(state.range(0)));
  const planner::Waypoints input = robot::paper_joint_path("5.2-line");
  const sim::RunRecord run = sim::simulate(scenario, input);
  MujocoReplay replay(scenario, input, run);
  for (auto _ : state) state.SetIterationTime(replay.cpu_s_per_simulated_s());
  realtime_factor(state);
}

void BM_MujocoStep(benchmark::State& state) { mujoco_step(state, sim::PlantPreset::Loaded); }
void BM_MujocoStepBench(benchmark::State& state) {
  mujoco_step(state, sim::PlantPreset::PaperBench);
}

// The two in turn, each iteration a run of the loop and MuJoCo's replay of it, so that both see
// the same load of the machine: harness_overhead_pct = 100 (loop / mj_step - 1) over all
// iterations (issue 12's goal: at most 25), with each one's real-time factor. Time: the loop's.
void harness_overhead(benchmark::State& state, sim::PlantPreset preset) {
  const sim::Scenario scenario = paper_line_scenario(preset, static_cast<double>(state.range(0)));
  const planner::Waypoints input = robot::paper_joint_path("5.2-line");
  const sim::RunRecord first = sim::simulate(scenario, input);
  MujocoReplay replay(scenario, input, first);
  double loop = 0, mujoco = 0;
  for (auto _ : state) {
    const sim::RunRecord r = sim::simulate(scenario, input);
    const double simulated = static_cast<double>(r.t.size()) * scenario.planner.options.period;
    const double l = r.cpu_s / simulated, m = replay.cpu_s_per_simulated_s();
    loop += l;
    mujoco += m;
    state.SetIterationTime(l);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["harness_overhead_pct"] = 100 * (loop / mujoco - 1);
  state.counters["loop_x"] = n / loop;
  state.counters["mj_step_x"] = n / mujoco;
}

void BM_HarnessOverhead(benchmark::State& state) {
  harness_overhead(state, sim::PlantPreset::Loaded);
}
void BM_HarnessOverheadBench(benchmark::State& state) {
  harness_overhead(state, sim::PlantPreset::PaperBench);
}

// On a shared machine the least time of the repetitions is the one least disturbed
// (--benchmark_repetitions=N shows it as _min).
double least(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// Each benchmark at the drives' inner rates of issue 12 (2, 4 and 8 kHz, the physics rates),
// timed by the CPU time per simulated second it sets itself, in milliseconds.
void at_each_rate(benchmark::internal::Benchmark* b) {
  b->Arg(2000)->Arg(4000)->Arg(8000)->UseManualTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_SimulatedLoopPaperLine)->Apply(at_each_rate)->ComputeStatistics("min", least);
BENCHMARK(BM_MujocoStep)->Apply(at_each_rate)->ComputeStatistics("min", least);
BENCHMARK(BM_SimulatedLoopPaperLineBench)->Apply(at_each_rate)->ComputeStatistics("min", least);
BENCHMARK(BM_MujocoStepBench)->Apply(at_each_rate)->ComputeStatistics("min", least);

BENCHMARK(BM_HarnessOverhead)->Apply(at_each_rate);
BENCHMARK(BM_HarnessOverheadBench)->Apply(at_each_rate);

}  // namespace
