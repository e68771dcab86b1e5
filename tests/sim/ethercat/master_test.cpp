// The master and the bus end to end with fake axes: ESM start-up, the CiA 402 enable sequence,
// transport delay, the watchdog against lost frames, jitter determinism and recovery.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "fake_axis.hpp"
#include "mrtsltp/sim/ethercat/cia402.hpp"
#include "mrtsltp/sim/ethercat/counts.hpp"
#include "mrtsltp/sim/ethercat/master.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

using testing::FakeAxis;
namespace sw = statusword;

// A master with `n` drives on fake axes, the axes stepping after each cycle like the physics.
struct Rig {
  Rig(const BusParameters& bus, std::vector<double> start_rad = {0.0, 0.0},
      const DriveParameters& drive = {})
      : axes(start_rad.size()), master(bus, drives(drive, start_rad)) {}

  std::vector<Drive> drives(const DriveParameters& p, const std::vector<double>& start) {
    std::vector<Drive> d;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      axes[i].position_rad = start[i];
      d.emplace_back(p, axes[i]);
    }
    return d;
  }
  CycleReport cycle() {
    const CycleReport r = master.cycle();
    for (FakeAxis& a : axes) a.step(0.001);
    return r;
  }
  // Cycles until `done` holds (true) or `limit` cycles have passed (false).
  bool run_until(const std::function<bool()>& done, int limit) {
    for (int k = 0; k < limit; ++k) {
      if (done()) return true;
      cycle();
    }
    return done();
  }
  void bring_up_and_enable() {
    master.request_state(AlState::kOp);
    ASSERT_TRUE(run_until([this] { return master.operational(); }, 50));
    master.enable();
    ASSERT_TRUE(run_until([this] { return master.enabled(); }, 50));
  }
  double cpr() const { return master.drive(0).counts_per_rad(); }

  std::vector<FakeAxis> axes;
  Master master;
};

TEST(EthercatMaster, BringUpPassesThroughEveryEsmStateInOrder) {
  BusParameters bus;
  bus.output_delay_cycles = 0;  // so that the frame of the Pre-Op cycle comes back too
  bus.input_delay_cycles = 0;
  Rig rig(bus);
  rig.master.request_state(AlState::kOp);
  std::vector<AlState> seen;
  std::vector<std::uint16_t> wkc;
  for (int k = 0; k < 20; ++k) {
    const CycleReport r = rig.cycle();
    const AlState s = rig.master.al_status(0).state;
    if (seen.empty() || seen.back() != s) seen.push_back(s);
    if (r.frame_received && (wkc.empty() || wkc.back() != r.working_counter)) {
      wkc.push_back(r.working_counter);
    }
    EXPECT_FALSE(rig.master.al_status(0).error) << "cycle " << k;
  }
  EXPECT_EQ(seen, (std::vector<AlState>{AlState::kPreOp, AlState::kSafeOp, AlState::kOp}));
  EXPECT_TRUE(rig.master.operational());
  // Working counter of the returning frames: 0 (Pre-Op), 1 per drive (Safe-Op), 3 per drive (Op).
  EXPECT_EQ(wkc, (std::vector<std::uint16_t>{0, 2, 6}));
  EXPECT_EQ(rig.master.cycle().expected_working_counter, 6);
}

TEST(EthercatMaster, EnableRunsTheCia402SequenceWithoutMovingTheAxes) {
  Rig rig(BusParameters{}, {0.7, -1.2});
  rig.master.request_state(AlState::kOp);
  ASSERT_TRUE(rig.run_until([&] { return rig.master.operational(); }, 50));
  rig.master.enable();
  std::vector<std::uint16_t> controlwords{rig.master.output(1).controlword};
  for (int k = 0; k < 30; ++k) {
    rig.cycle();
    const std::uint16_t c = rig.master.output(1).controlword;
    if (controlwords.back() != c) controlwords.push_back(c);
  }
  EXPECT_EQ(controlwords, (std::vector<std::uint16_t>{0x00, 0x06, 0x07, 0x0F}));
  EXPECT_TRUE(rig.master.enabled());
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(rig.master.drive(i).state(), State::kOperationEnabled);
    EXPECT_TRUE(rig.master.input(i).statusword & sw::kCspFollowsTarget);
    EXPECT_EQ(rig.master.input(i).modes_of_operation_display, kModeCyclicSynchronousPosition);
  }
  EXPECT_NEAR(rig.axes[0].last.position_rad, 0.7, 0.5 / rig.cpr());
  EXPECT_NEAR(rig.axes[1].last.position_rad, -1.2, 0.5 / rig.cpr());
  EXPECT_NEAR(rig.axes[1].position_rad, -1.2, 0.5 / rig.cpr());
}

// Commanded counts per cycle and the cycle's target, with `delay` cycles on the way out.
void expect_output_shift(std::uint32_t delay) {
  BusParameters bus;
  bus.output_delay_cycles = delay;
  bus.input_delay_cycles = 0;
  Rig rig(bus, {0.0});
  rig.bring_up_and_enable();
  const std::int32_t base = rig.master.input(0).position_actual;
  std::vector<std::int64_t> sent, commanded;
  for (int k = 1; k <= 40; ++k) {
    const std::int32_t target = base + 1000 * k;
    rig.master.set_target(0, target);
    rig.cycle();
    sent.push_back(target);
    commanded.push_back(to_counts(rig.axes[0].last.position_rad, rig.cpr()));
  }
  for (std::size_t k = delay; k < sent.size(); ++k) {
    EXPECT_EQ(commanded[k], sent[k - delay]) << "delay " << delay << ", cycle " << k;
  }
  if (delay > 0) {
    EXPECT_NE(commanded[delay], sent[delay]);  // the shift is real
  }
}

TEST(EthercatMaster, OutputDelayOfNCyclesShiftsTheCommandedPositionByN) {
  for (std::uint32_t n : {0u, 1u, 3u}) expect_output_shift(n);
}

TEST(EthercatMaster, InputDelayOfNCyclesShiftsThePositionActualByN) {
  for (std::uint32_t n : {0u, 2u, 5u}) {
    BusParameters bus;
    bus.output_delay_cycles = 0;
    bus.input_delay_cycles = n;
    Rig rig(bus, {0.0});
    rig.bring_up_and_enable();
    const std::int32_t base = rig.master.input(0).position_actual;
    std::vector<std::int32_t> true_actual, reported;
    for (int k = 1; k <= 40; ++k) {
      // What the drive's encoder reads in this cycle: the position before the physics step.
      true_actual.push_back(rad_to_bus_counts(rig.axes[0].position_rad, rig.cpr()));
      rig.master.set_target(0, base + 777 * k);
      rig.cycle();
      reported.push_back(rig.master.input(0).position_actual);
    }
    for (std::size_t k = n; k < reported.size(); ++k) {
      EXPECT_EQ(reported[k], true_actual[k - n]) << "delay " << n << ", cycle " << k;
    }
  }
}

TEST(EthercatMaster, DefaultRoundTripIsOutputDelayPlusPhysicsPlusInputDelay) {
  Rig rig(BusParameters{}, {0.0});  // delays 1 and 1
  rig.bring_up_and_enable();
  const std::int32_t base = rig.master.input(0).position_actual;
  std::vector<std::int32_t> sent, read;
  for (int k = 1; k <= 40; ++k) {
    sent.push_back(base + 500 * k);
    rig.master.set_target(0, sent.back());
    rig.cycle();
    read.push_back(rig.master.input(0).position_actual);
  }
  // The ideal axis reaches each command in one step: what is read in cycle k was sent in k - 3.
  for (std::size_t k = 3; k < read.size(); ++k) EXPECT_EQ(read[k], sent[k - 3]) << "cycle " << k;
}

// Runs an enabled rig whose frames sent in cycles [first, first + count) are lost.
struct LossRun {
  std::vector<bool> received;
  State final_state;
  TxPdo final_input;
  AlStatus final_al;
};
LossRun run_with_lost_frames(std::uint64_t first, std::uint32_t count) {
  BusParameters bus;
  for (std::uint32_t k = 0; k < count; ++k) bus.lost_cycles.push_back(first + k);
  Rig rig(bus, {0.3});
  rig.bring_up_and_enable();
  EXPECT_LT(rig.master.cycles(), first) << "the losses must come after the enable";
  LossRun run;
  while (rig.master.cycles() < first + 100) run.received.push_back(rig.cycle().frame_received);
  run.final_state = rig.master.drive(0).state();
  run.final_input = rig.master.input(0);
  run.final_al = rig.master.al_status(0);
  return run;
}

TEST(EthercatMaster, LostFramesUpToTheWatchdogLimitDoNotFault) {
  const std::uint32_t limit = DriveParameters{}.max_missed_frames;
  const LossRun run = run_with_lost_frames(100, limit);
  EXPECT_EQ(run.final_state, State::kOperationEnabled);
  EXPECT_EQ(run.final_input.error_code, error_code::kNone);
  EXPECT_EQ(run.final_al.state, AlState::kOp);
  // The master saw exactly the lost frames missing, output + input delay (2 cycles) later.
  const std::size_t offset = run.received.size() - 100;  // index of cycle 100
  for (std::size_t k = 0; k < 100; ++k) {
    const bool lost = k >= 2 && k < 2 + limit;
    EXPECT_EQ(run.received[offset + k], !lost) << "cycle " << 100 + k;
  }
}

TEST(EthercatMaster, LostFramesBeyondTheWatchdogLimitFault) {
  const std::uint32_t limit = DriveParameters{}.max_missed_frames;
  const LossRun run = run_with_lost_frames(100, limit + 1);
  EXPECT_EQ(run.final_state, State::kFault);
  EXPECT_EQ(run.final_input.error_code, error_code::kWatchdog);  // seen by the master, in Safe-Op
  EXPECT_EQ(decode_state(run.final_input.statusword), State::kFault);
  EXPECT_EQ(run.final_al.state, AlState::kSafeOp);
  EXPECT_TRUE(run.final_al.error);
  EXPECT_EQ(run.final_al.code, al_status_code::kSyncManagerWatchdog);
}

TEST(EthercatMaster, RecoversFromAWatchdogFaultOnRequest) {
  BusParameters bus;
  bus.lost_cycles = {100, 101, 102, 103, 104, 105};
  Rig rig(bus, {0.3, -0.4});
  rig.bring_up_and_enable();
  ASSERT_TRUE(rig.run_until([&] { return rig.master.drive(0).state() == State::kFault; }, 200));
  // Errors are never acknowledged on their own.
  for (int k = 0; k < 20; ++k) rig.cycle();
  EXPECT_FALSE(rig.master.operational());
  rig.master.request_state(AlState::kOp);
  ASSERT_TRUE(rig.run_until([&] { return rig.master.operational(); }, 50));
  EXPECT_EQ(rig.master.drive(0).state(), State::kFault);  // and faults are never reset on their own
  rig.master.reset_faults();
  ASSERT_TRUE(rig.run_until([&] { return rig.master.enabled(); }, 50));
  EXPECT_EQ(rig.master.input(0).error_code, error_code::kNone);
  EXPECT_NEAR(rig.axes[0].last.position_rad, 0.3, 0.5 / rig.cpr());
  EXPECT_NEAR(rig.axes[1].last.position_rad, -0.4, 0.5 / rig.cpr());
}

TEST(EthercatMaster, QuickStopAndDisable) {
  Rig rig(BusParameters{});
  rig.bring_up_and_enable();
  rig.master.quick_stop();
  ASSERT_TRUE(
      rig.run_until([&] { return rig.master.drive(0).state() == State::kSwitchOnDisabled; }, 50));
  EXPECT_FALSE(rig.axes[0].powered);
  rig.master.enable();
  ASSERT_TRUE(rig.run_until([&] { return rig.master.enabled(); }, 50));
  rig.master.disable();
  ASSERT_TRUE(
      rig.run_until([&] { return rig.master.drive(1).state() == State::kSwitchOnDisabled; }, 50));
  EXPECT_FALSE(rig.axes[1].powered);
}

// Per-cycle trace of a run with jitter and random loss.
std::vector<std::uint64_t> jitter_trace(std::uint64_t seed, int* late, int* missing) {
  BusParameters bus;
  bus.jitter_probability = 0.2;
  bus.loss_probability = 0.01;
  bus.seed = seed;
  Rig rig(bus);
  rig.bring_up_and_enable();
  std::vector<std::uint64_t> trace;
  *late = *missing = 0;
  for (int k = 0; k < 3000; ++k) {
    const CycleReport r = rig.cycle();
    if (!r.frame_received) {
      ++*missing;
      trace.push_back(0);
      continue;
    }
    const std::uint64_t age = r.cycle - r.frame_sent_cycle;
    EXPECT_TRUE(age == 2 || age == 3) << "cycle " << r.cycle;
    *late += age == 3 ? 1 : 0;
    trace.push_back(r.frame_sent_cycle * 65536 + rig.master.input(0).statusword);
  }
  return trace;
}

TEST(EthercatMaster, JitterAndLossAreDeterministicForASeed) {
  int late_a = 0, missing_a = 0, late_b = 0, missing_b = 0, late_c = 0, missing_c = 0;
  const auto a = jitter_trace(7, &late_a, &missing_a);
  const auto b = jitter_trace(7, &late_b, &missing_b);
  const auto c = jitter_trace(8, &late_c, &missing_c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_GT(late_a, 100);
  EXPECT_GT(missing_a, 100);
}

TEST(EthercatMaster, FaultResetIsNotSentWithoutAFault) {
  Rig rig(BusParameters{});
  rig.bring_up_and_enable();
  rig.master.reset_faults();  // nothing in Fault: no bit 7
  for (int k = 0; k < 10; ++k) {
    rig.cycle();
    EXPECT_FALSE(rig.master.output(0).controlword & controlword::kFaultResetBit);
  }
  EXPECT_TRUE(rig.master.enabled());
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
