// One CiA 402 drive against a fake axis: the state machine through the controlword and statusword,
// safe enable, quick stop, the following-error fault, the watchdog, feedforward and torque limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "fake_axis.hpp"
#include "mrtsltp/sim/ethercat/cia402.hpp"
#include "mrtsltp/sim/ethercat/counts.hpp"
#include "mrtsltp/sim/ethercat/drive.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

using testing::FakeAxis;
using testing::rx;
namespace cw = controlword;
namespace sw = statusword;

// A drive on a fake axis, brought to ESM Op.
struct Bench {
  explicit Bench(const DriveParameters& parameters = {}, double start_rad = 0.0)
      : drive((axis.position_rad = start_rad, parameters), axis) {
    testing::to_op(drive, axis);
  }
  TxPdo step(std::uint16_t controlword, std::int32_t target, std::int8_t mode = 8,
             std::int32_t velocity_offset = 0, std::int16_t torque_offset = 0) {
    return testing::run(drive, axis, rx(controlword, target, mode, velocity_offset, torque_offset));
  }
  TxPdo step(std::uint16_t controlword) { return step(controlword, actual_counts()); }
  TxPdo miss() {
    drive.cycle(nullptr);
    axis.step(drive.parameters().cycle_time_s);
    return drive.status();
  }
  std::int32_t actual_counts() const { return rad_to_bus_counts(axis.position_rad, cpr()); }
  double cpr() const { return drive.counts_per_rad(); }
  void enable() {
    step(cw::kShutdown);
    step(cw::kSwitchOn);
    step(cw::kEnableOperation);
  }

  FakeAxis axis;
  Drive drive;
};

// The standard's statusword patterns (mask, value), written out from IEC 61800-7-201.
bool shows(std::uint16_t statusword, State s) {
  struct P {
    std::uint16_t mask, value;
  };
  static const P p[kStateCount] = {{0x4F, 0x00}, {0x4F, 0x40}, {0x6F, 0x21}, {0x6F, 0x23},
                                   {0x6F, 0x27}, {0x6F, 0x07}, {0x4F, 0x0F}, {0x4F, 0x08}};
  const P& q = p[static_cast<int>(s)];
  return (statusword & q.mask) == q.value;
}

// Brings a fresh bench into `start` (Quick stop active needs option code 6 to stay there).
void reach(Bench& b, State start) {
  switch (start) {
    case State::kSwitchOnDisabled: b.step(cw::kDisableVoltage); break;
    case State::kReadyToSwitchOn: b.step(cw::kShutdown); break;
    case State::kSwitchedOn:
      b.step(cw::kShutdown);
      b.step(cw::kSwitchOn);
      break;
    case State::kOperationEnabled: b.enable(); break;
    case State::kQuickStopActive:
      b.enable();
      b.step(cw::kQuickStop);
      b.step(cw::kQuickStop);
      break;
    case State::kFault:
      // The master drops the slave to Safe-Op while the axis is enabled: fault 0x7500.
      b.enable();
      b.drive.write_al_control(0x04);
      b.step(cw::kEnableOperation);  // fault reaction
      b.step(cw::kEnableOperation);  // fault
      b.drive.write_al_control(0x08);
      break;
    default: FAIL() << "not a start state of this test";
  }
  ASSERT_TRUE(shows(b.drive.status().statusword, start))
      << "could not reach " << to_string(start) << ": 0x" << std::hex
      << b.drive.status().statusword;
}

TEST(EthercatDrive, StateTableThroughControlwordAndStatusword) {
  const State kSod = State::kSwitchOnDisabled, kRdy = State::kReadyToSwitchOn,
              kOn = State::kSwitchedOn, kOp = State::kOperationEnabled,
              kQs = State::kQuickStopActive, kFlt = State::kFault;
  const std::uint16_t commands[] = {cw::kShutdown,       cw::kSwitchOn,  cw::kEnableOperation,
                                    cw::kDisableVoltage, cw::kQuickStop, cw::kFaultReset};
  struct Row {
    State start;
    State next[6];  // per command above
  };
  const Row table[] = {
      //         0x06  0x07  0x0F  0x00  0x02  0x80
      {kSod, {kRdy, kSod, kSod, kSod, kSod, kSod}},
      {kRdy, {kRdy, kOn, kOp, kSod, kSod, kRdy}},    // 3, 3+4, 7, 7
      {kOn, {kRdy, kOn, kOp, kSod, kSod, kOn}},      // 6, 4, 10, 10
      {kOp, {kRdy, kOn, kOp, kSod, kQs, kOp}},       // 8, 5, 9, 11
      {kQs, {kQs, kQs, kOp, kSod, kQs, kQs}},        // 16 (option 6), 12
      {kFlt, {kFlt, kFlt, kFlt, kFlt, kFlt, kSod}},  // 15
  };
  DriveParameters p;
  p.quick_stop_option = QuickStopOption::kRampAndStay;
  for (const Row& row : table) {
    for (int c = 0; c < 6; ++c) {
      Bench b(p);
      reach(b, row.start);
      const TxPdo out = b.step(commands[c]);
      EXPECT_TRUE(shows(out.statusword, row.next[c]))
          << to_string(row.start) << " + 0x" << std::hex << commands[c] << " gave statusword 0x"
          << out.statusword << ", expected " << to_string(row.next[c]);
      EXPECT_EQ(b.drive.state(), row.next[c]);
      EXPECT_TRUE(out.statusword & sw::kRemote);
      // Bit 12 exactly in Operation enabled (the target is the position actual: coherent).
      EXPECT_EQ((out.statusword & sw::kCspFollowsTarget) != 0, row.next[c] == kOp);
      // The axis is powered exactly in the states with the drive function enabled.
      EXPECT_EQ(b.axis.powered, row.next[c] == kOp || row.next[c] == kQs);
    }
  }
}

TEST(EthercatDrive, PowerOnInitialisesIntoSwitchOnDisabled) {
  FakeAxis axis;
  Drive drive(DriveParameters{}, axis);
  EXPECT_TRUE(shows(decode(drive.inputs()).statusword, State::kNotReadyToSwitchOn));  // 0
  drive.cycle(nullptr);  // 1, even without a bus
  EXPECT_TRUE(shows(drive.status().statusword, State::kSwitchOnDisabled));
  EXPECT_FALSE(drive.status().statusword & sw::kRemote);  // ESM still in Init
  const RxPdoBytes enable = rx(cw::kShutdown);
  drive.cycle(&enable);  // outputs are ignored outside Op
  EXPECT_EQ(drive.state(), State::kSwitchOnDisabled);
}

TEST(EthercatDrive, FaultResetNeedsARisingEdge) {
  DriveParameters p;
  p.following_error_window_counts = 1000;
  Bench b(p);
  b.enable();
  b.axis.blocked = true;
  TxPdo out;
  for (int k = 0; k < 100 && !shows(out.statusword, State::kFaultReactionActive); ++k) {
    out = b.step(cw::kEnableOperation, 5000);
  }
  ASSERT_TRUE(shows(out.statusword, State::kFaultReactionActive));
  // Bit 7 goes high during the fault reaction (which ignores it) and stays high: no edge in Fault.
  for (int k = 0; k < 5; ++k) out = b.step(cw::kFaultReset);
  EXPECT_TRUE(shows(out.statusword, State::kFault));
  EXPECT_EQ(out.error_code, error_code::kFollowingError);
  out = b.step(cw::kDisableVoltage);
  EXPECT_TRUE(shows(out.statusword, State::kFault));
  out = b.step(cw::kFaultReset);  // 0 -> 1
  EXPECT_TRUE(shows(out.statusword, State::kSwitchOnDisabled));
  EXPECT_EQ(out.error_code, error_code::kNone);
  EXPECT_FALSE(out.statusword & sw::kCspFollowingError);
  // Held high, bit 7 is no command: the drive can be enabled only after it falls.
  out = b.step(cw::kFaultReset | cw::kShutdown);
  EXPECT_TRUE(shows(out.statusword, State::kSwitchOnDisabled));
  out = b.step(cw::kShutdown);
  EXPECT_TRUE(shows(out.statusword, State::kReadyToSwitchOn));
}

TEST(EthercatDrive, SafeEnableLatchesThePositionAndIgnoresAStaleTarget) {
  const double start = 1.0;
  Bench b(DriveParameters{}, start);
  const std::int32_t stale = 0;  // what a careless master left in the target: 1 rad away
  b.step(cw::kShutdown, stale);
  b.step(cw::kSwitchOn, stale);
  const int before = b.axis.commands;
  TxPdo out = b.step(cw::kEnableOperation, stale);
  ASSERT_TRUE(shows(out.statusword, State::kOperationEnabled));
  ASSERT_EQ(b.axis.commands, before + 1);
  // The first command is the position actual value, not the target: no jump.
  EXPECT_NEAR(b.axis.last.position_rad, start, 0.5 / b.cpr());
  EXPECT_EQ(b.axis.last.position_rad, counts_to_rad(to_counts(start, b.cpr()), b.cpr()));
  EXPECT_FALSE(out.statusword & sw::kCspFollowsTarget);
  EXPECT_TRUE(out.statusword & sw::kWarning);
  for (int k = 0; k < 20; ++k) {
    out = b.step(cw::kEnableOperation, stale);
    EXPECT_NEAR(b.axis.last.position_rad, start, 0.5 / b.cpr());
  }
  // Just outside the window is still ignored; inside it is taken, and from then on followed.
  const std::int32_t latched = rad_to_bus_counts(start, b.cpr());
  const std::int32_t window = static_cast<std::int32_t>(b.drive.parameters().enable_window_counts);
  out = b.step(cw::kEnableOperation, latched + window + 1);
  EXPECT_FALSE(out.statusword & sw::kCspFollowsTarget);
  out = b.step(cw::kEnableOperation, latched + window);
  EXPECT_TRUE(out.statusword & sw::kCspFollowsTarget);
  EXPECT_FALSE(out.statusword & sw::kWarning);
  EXPECT_EQ(b.axis.last.position_rad, counts_to_rad(std::int64_t{latched} + window, b.cpr()));
  out = b.step(cw::kEnableOperation, latched + 10 * window);  // the gate is for the enable only
  EXPECT_EQ(b.axis.last.position_rad, counts_to_rad(std::int64_t{latched} + 10 * window, b.cpr()));
}

TEST(EthercatDrive, CoherentTargetIsFollowedFromTheEnableCycle) {
  Bench b(DriveParameters{}, -0.3);
  b.step(cw::kShutdown);
  b.step(cw::kSwitchOn);
  const TxPdo out = b.step(cw::kEnableOperation);  // target = position actual (standard procedure)
  EXPECT_TRUE(out.statusword & sw::kCspFollowsTarget);
  EXPECT_FALSE(out.statusword & sw::kWarning);
}

// Sends a target ramp at `velocity` rad/s for `cycles` cycles, from the current position.
void ramp(Bench& b, double velocity, int cycles) {
  const double t = b.drive.parameters().cycle_time_s;
  const double start = b.axis.last.position_rad;
  for (int k = 1; k <= cycles; ++k) {
    b.step(cw::kEnableOperation, rad_to_bus_counts(start + velocity * t * k, b.cpr()));
  }
}

TEST(EthercatDrive, QuickStopDeceleratesOnTheRampThenSwitchesOnDisabled) {
  Bench b;
  b.enable();
  const double v0 = 1.0, t = 0.001, a = b.drive.parameters().quick_stop_deceleration_rad_s2;
  ramp(b, v0, 50);
  std::vector<double> commanded{b.axis.last.position_rad};
  TxPdo out = b.step(cw::kQuickStop, 0);  // the target is irrelevant from now on
  ASSERT_TRUE(shows(out.statusword, State::kQuickStopActive));
  EXPECT_FALSE(out.statusword & sw::kQuickStop);  // bit 5 is active low
  commanded.push_back(b.axis.last.position_rad);
  int cycles = 1;
  while (b.drive.state() == State::kQuickStopActive && cycles < 1000) {
    out = b.step(cw::kQuickStop, 0);
    if (b.axis.powered) commanded.push_back(b.axis.last.position_rad);
    ++cycles;
  }
  EXPECT_TRUE(shows(out.statusword, State::kSwitchOnDisabled));  // 12, option code 2
  EXPECT_FALSE(b.axis.powered);
  // The commanded velocity falls by a T per cycle, from v0 to 0, in v0 / a (the last step may
  // be shorter: the ramp stops exactly at zero).
  for (std::size_t k = 1; k + 1 < commanded.size(); ++k) {
    const double v_prev = (commanded[k] - commanded[k - 1]) / t;
    const double v = (commanded[k + 1] - commanded[k]) / t;
    if (k + 2 < commanded.size()) {
      EXPECT_NEAR(v_prev - v, a * t, 1e-6) << "cycle " << k;
    }
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v_prev - v, a * t + 1e-6);
  }
  EXPECT_NEAR(commanded.size() - 1, v0 / (a * t), 1.0);
  const double distance = commanded.back() - commanded.front();
  EXPECT_NEAR(distance, v0 * v0 / (2.0 * a), a * t * t * 10);
}

TEST(EthercatDrive, QuickStopWithOptionSixStaysAndReEnablesSafely) {
  DriveParameters p;
  p.quick_stop_option = QuickStopOption::kRampAndStay;
  Bench b(p);
  b.enable();
  ramp(b, 0.5, 20);
  TxPdo out;
  for (int k = 0; k < 100; ++k) out = b.step(cw::kQuickStop, 0);
  EXPECT_TRUE(shows(out.statusword, State::kQuickStopActive));
  EXPECT_TRUE(b.axis.powered);
  EXPECT_TRUE(out.statusword & sw::kTargetReached);  // stopped and in the position window
  // 16: back to Operation enabled. The target (0, stale) is ignored; the position is latched.
  const double held = b.axis.position_rad;
  out = b.step(cw::kEnableOperation, 0);
  EXPECT_TRUE(shows(out.statusword, State::kOperationEnabled));
  EXPECT_FALSE(out.statusword & sw::kCspFollowsTarget);
  EXPECT_NEAR(b.axis.last.position_rad, held, 0.5 / b.cpr());
}

TEST(EthercatDrive, BlockedJointTripsTheFollowingErrorWithinTheTimeOut) {
  DriveParameters p;  // default window (one motor revolution) and time-out (10 ms)
  Bench b(p);
  b.enable();
  b.axis.blocked = true;
  const double v = 2.0, t = p.cycle_time_s;
  int first_over = -1, fault = -1;
  TxPdo out;
  for (int k = 1; k <= 200 && fault < 0; ++k) {
    out = b.step(cw::kEnableOperation, rad_to_bus_counts(v * t * k, b.cpr()));
    if (first_over < 0 && std::llabs(out.following_error) > p.following_error_window_counts) {
      first_over = k;
    }
    if (shows(out.statusword, State::kFaultReactionActive)) fault = k;
  }
  ASSERT_GT(first_over, 0);
  ASSERT_GT(fault, 0) << "a blocked joint must fault";
  // Over the window for longer than 10 ms: the 11th cycle over it faults.
  EXPECT_EQ(fault - first_over, 10);
  EXPECT_EQ(out.error_code, error_code::kFollowingError);
  EXPECT_TRUE(out.statusword & sw::kCspFollowingError);
  EXPECT_GT(out.following_error, 0);  // demand ahead of the actual position
  // The fault reaction ramps the demand down from 2 rad/s (100 ms), then drops the power.
  for (int k = 0; k < 1000 && b.drive.state() == State::kFaultReactionActive; ++k) {
    out = b.step(cw::kEnableOperation, 0);
  }
  EXPECT_TRUE(shows(out.statusword, State::kFault));
  EXPECT_EQ(out.error_code, error_code::kFollowingError);
  EXPECT_FALSE(b.axis.powered);
}

TEST(EthercatDrive, FreeJointFollowingTheSameRampDoesNotFault) {
  Bench b;
  b.enable();
  const double v = 2.0, t = 0.001;
  for (int k = 1; k <= 500; ++k) {
    const TxPdo out = b.step(cw::kEnableOperation, rad_to_bus_counts(v * t * k, b.cpr()));
    ASSERT_TRUE(shows(out.statusword, State::kOperationEnabled)) << "cycle " << k;
    EXPECT_LE(std::abs(out.following_error), 1);
  }
}

TEST(EthercatDrive, FollowingErrorTimeOutIsExact) {
  DriveParameters p;
  p.following_error_window_counts = 10000;
  p.following_error_timeout_ms = 10;
  Bench b(p);
  b.enable();
  b.axis.blocked = true;
  const std::int32_t far = 20000;
  // 10 cycles above the window (not longer than 10 ms), then back: no fault.
  for (int k = 0; k < 10; ++k) b.step(cw::kEnableOperation, far);
  TxPdo out = b.step(cw::kEnableOperation, 0);
  EXPECT_TRUE(shows(out.statusword, State::kOperationEnabled));
  for (int k = 0; k < 5; ++k) out = b.step(cw::kEnableOperation, 0);
  EXPECT_TRUE(shows(out.statusword, State::kOperationEnabled));
  // The demand reaches `far` one cycle after it is sent: the 12th such cycle is the 11th over.
  for (int k = 0; k < 11; ++k) out = b.step(cw::kEnableOperation, far);
  EXPECT_TRUE(shows(out.statusword, State::kOperationEnabled));
  out = b.step(cw::kEnableOperation, far);
  EXPECT_TRUE(shows(out.statusword, State::kFaultReactionActive));
}

TEST(EthercatDrive, FaultReactionDisableDropsThePowerAtOnce) {
  DriveParameters p;
  p.fault_reaction = FaultReaction::kDisableDrive;
  p.following_error_window_counts = 1000;
  p.following_error_timeout_ms = 0;
  Bench b(p);
  b.enable();
  b.axis.blocked = true;
  b.step(cw::kEnableOperation, 5000);
  TxPdo out = b.step(cw::kEnableOperation, 5000);  // first cycle over the window, time-out 0
  EXPECT_TRUE(shows(out.statusword, State::kFaultReactionActive));
  EXPECT_FALSE(b.axis.powered);
  out = b.step(cw::kEnableOperation, 5000);
  EXPECT_TRUE(shows(out.statusword, State::kFault));
}

TEST(EthercatDrive, WatchdogTripsAfterMaxMissedFramesAndHoldsTheTargetUntilThen) {
  Bench b;
  b.enable();
  ramp(b, 1.0, 30);
  const double held = b.axis.last.position_rad;
  const std::uint32_t tolerated = b.drive.parameters().max_missed_frames;
  TxPdo out;
  for (std::uint32_t k = 0; k < tolerated; ++k) {
    out = b.miss();
    EXPECT_TRUE(shows(out.statusword, State::kOperationEnabled));
    EXPECT_EQ(b.axis.last.position_rad, held);  // the last target stays in force
  }
  out = b.miss();
  EXPECT_TRUE(shows(out.statusword, State::kFaultReactionActive));
  EXPECT_EQ(out.error_code, error_code::kWatchdog);
  EXPECT_EQ(b.drive.al_status().state, AlState::kSafeOp);
  EXPECT_TRUE(b.drive.al_status().error);
  EXPECT_EQ(b.drive.al_status().code, al_status_code::kSyncManagerWatchdog);
  EXPECT_FALSE(out.statusword & sw::kRemote);
  for (int k = 0; k < 1000 && b.drive.state() == State::kFaultReactionActive; ++k) out = b.miss();
  EXPECT_TRUE(shows(out.statusword, State::kFault));
  EXPECT_EQ(out.error_code, error_code::kWatchdog);  // the first cause, not the later 0x7500
  EXPECT_FALSE(b.axis.powered);
}

TEST(EthercatDrive, FaultReactionRampDeceleratesAMovingAxisThenDisables) {
  Bench b;
  b.enable();
  const double v0 = 1.0, t = 0.001, a = b.drive.parameters().quick_stop_deceleration_rad_s2;
  ramp(b, v0, 30);
  const double from = b.axis.last.position_rad;
  b.drive.write_al_control(0x04);  // the master drops the slave out of Op while it moves
  TxPdo out = b.step(cw::kEnableOperation);
  ASSERT_TRUE(shows(out.statusword, State::kFaultReactionActive));
  EXPECT_EQ(out.error_code, error_code::kCommunication);
  double previous = from, v_previous = v0;
  int cycles = 1;
  while (b.drive.state() == State::kFaultReactionActive && cycles < 1000) {
    const double v = (b.axis.last.position_rad - previous) / t;
    EXPECT_LE(v, v_previous + 1e-6);  // decelerating, never faster
    previous = b.axis.last.position_rad;
    v_previous = v;
    out = b.step(cw::kEnableOperation);
    ++cycles;
  }
  EXPECT_TRUE(shows(out.statusword, State::kFault));
  EXPECT_FALSE(b.axis.powered);
  EXPECT_NEAR(cycles, v0 / (a * t), 2.0);
  EXPECT_NEAR(previous - from, v0 * v0 / (2.0 * a), 10 * a * t * t);
}

TEST(EthercatDrive, WatchdogCountsOnlyConsecutiveMisses) {
  Bench b;
  b.enable();
  const std::uint32_t tolerated = b.drive.parameters().max_missed_frames;
  for (int round = 0; round < 20; ++round) {
    for (std::uint32_t k = 0; k < tolerated; ++k) b.miss();
    const TxPdo out = b.step(cw::kEnableOperation);
    ASSERT_TRUE(shows(out.statusword, State::kOperationEnabled)) << "round " << round;
  }
  EXPECT_EQ(b.drive.al_status().state, AlState::kOp);
}

TEST(EthercatDrive, LeavingOpWhileEnabledFaultsWithCommunicationError) {
  Bench b;
  b.enable();
  b.drive.write_al_control(0x04);
  TxPdo out = b.step(cw::kEnableOperation);
  EXPECT_TRUE(shows(out.statusword, State::kFaultReactionActive));
  EXPECT_EQ(out.error_code, error_code::kCommunication);
  // A disabled drive may leave Op without a fault.
  Bench idle;
  idle.step(cw::kShutdown);
  idle.drive.write_al_control(0x04);
  out = idle.step(cw::kShutdown);
  EXPECT_TRUE(shows(out.statusword, State::kReadyToSwitchOn));
  EXPECT_EQ(out.error_code, error_code::kNone);
}

TEST(EthercatDrive, OffsetsAreFeedforwardWhenEnabledAndTorqueIsLimited) {
  DriveParameters p;  // rated 100 Nm, max 300 Nm
  Bench b(p);
  b.enable();
  const std::int32_t one_rad_s = static_cast<std::int32_t>(std::llround(b.cpr()));
  b.step(cw::kEnableOperation, b.actual_counts(), 8, one_rad_s, 100);
  EXPECT_NEAR(b.axis.last.velocity_ff_rad_s, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(b.axis.last.torque_ff_nm, 10.0);  // 100 per mille of 100 Nm
  EXPECT_DOUBLE_EQ(b.axis.last.torque_limit_nm, 300.0);
  b.step(cw::kEnableOperation, b.actual_counts(), 8, 0, 5000);  // 500 Nm asked
  EXPECT_DOUBLE_EQ(b.axis.last.torque_ff_nm, 300.0);
  b.step(cw::kEnableOperation, b.actual_counts(), 8, 0, -5000);
  EXPECT_DOUBLE_EQ(b.axis.last.torque_ff_nm, -300.0);

  p.use_velocity_offset = false;
  p.use_torque_offset = false;
  Bench off(p);
  off.enable();
  off.step(cw::kEnableOperation, off.actual_counts(), 8, one_rad_s, 100);
  EXPECT_EQ(off.axis.last.velocity_ff_rad_s, 0.0);
  EXPECT_EQ(off.axis.last.torque_ff_nm, 0.0);
}

TEST(EthercatDrive, InternalLimitBitWhenTheServoSitsOnTheTorqueLimit) {
  Bench b;
  b.enable();
  b.axis.torque_nm = 299.0;
  TxPdo out = b.step(cw::kEnableOperation);
  EXPECT_FALSE(out.statusword & sw::kInternalLimitActive);
  EXPECT_EQ(out.torque_actual, 2990);  // per mille of the rated 100 Nm
  b.axis.torque_nm = -300.0;
  out = b.step(cw::kEnableOperation);
  EXPECT_TRUE(out.statusword & sw::kInternalLimitActive);
  EXPECT_EQ(out.torque_actual, -3000);
}

TEST(EthercatDrive, OnlyCyclicSynchronousPositionIsAccepted) {
  Bench b;
  // No mode assigned yet (0): Enable operation stops at Switched on.
  b.step(cw::kShutdown, 0, kModeNone);
  b.step(cw::kSwitchOn, 0, kModeNone);
  TxPdo out = b.step(cw::kEnableOperation, 0, kModeNone);
  EXPECT_TRUE(shows(out.statusword, State::kSwitchedOn));
  EXPECT_EQ(out.modes_of_operation_display, kModeNone);
  // Profile position (1) is rejected cleanly: display unchanged, warning, still no enable.
  out = b.step(cw::kEnableOperation, 0, 1);
  EXPECT_TRUE(shows(out.statusword, State::kSwitchedOn));
  EXPECT_TRUE(out.statusword & sw::kWarning);
  EXPECT_EQ(out.modes_of_operation_display, kModeNone);
  out = b.step(cw::kEnableOperation, 0, kModeCyclicSynchronousPosition);
  EXPECT_TRUE(shows(out.statusword, State::kOperationEnabled));
  EXPECT_EQ(out.modes_of_operation_display, kModeCyclicSynchronousPosition);
  EXPECT_FALSE(out.statusword & sw::kWarning);
  out = b.step(cw::kEnableOperation, 0, 9);  // CSV while running: rejected, CSP goes on
  EXPECT_TRUE(shows(out.statusword, State::kOperationEnabled));
  EXPECT_EQ(out.modes_of_operation_display, kModeCyclicSynchronousPosition);
  EXPECT_TRUE(out.statusword & sw::kWarning);
}

TEST(EthercatDrive, TxPdoReportsQuantisedActualValues) {
  Bench b(DriveParameters{}, 0.5);
  b.axis.velocity_rad_s = -0.25;
  const TxPdo out = b.step(cw::kDisableVoltage);
  EXPECT_EQ(out.position_actual, rad_to_bus_counts(0.5, b.cpr()));
  EXPECT_EQ(out.velocity_actual, std::llround(-0.25 * b.cpr()));
  EXPECT_EQ(out.following_error, 0);  // not under control
}

TEST(EthercatDrive, TargetReachedAfterThePositionWindowTime) {
  Bench b;
  b.enable();
  ramp(b, 0.5, 10);
  const std::int32_t hold = b.actual_counts();
  const std::uint32_t window_cycles = b.drive.parameters().position_window_time_ms;  // 1 ms cycle
  TxPdo out;
  for (std::uint32_t k = 0; k < window_cycles; ++k) {
    out = b.step(cw::kEnableOperation, hold);
    EXPECT_FALSE(out.statusword & sw::kTargetReached) << "cycle " << k;
  }
  out = b.step(cw::kEnableOperation, hold);
  EXPECT_TRUE(out.statusword & sw::kTargetReached);
  out = b.step(cw::kEnableOperation, hold + 1000);  // moving again
  out = b.step(cw::kEnableOperation, hold + 2000);
  EXPECT_FALSE(out.statusword & sw::kTargetReached);
}

TEST(EthercatDrive, TargetsAcrossTheI32WrapAreFollowedWithoutAJump) {
  DriveParameters p;
  const double cpr = counts_per_rad(p.encoder_bits, p.gear_ratio);
  const std::int64_t start = (std::int64_t{1} << 31) - 5000;  // 5000 counts below the wrap
  Bench b(p, counts_to_rad(start, cpr));
  b.enable();
  double previous = b.axis.last.position_rad;
  bool wrapped = false;
  for (int k = 1; k <= 20; ++k) {
    const std::int32_t target = wrap_counts(start + 1000 * k);
    const TxPdo out = b.step(cw::kEnableOperation, target);
    wrapped = wrapped || out.position_actual < 0;
    EXPECT_NEAR((b.axis.last.position_rad - previous) * cpr, 1000.0, 1e-3) << "cycle " << k;
    previous = b.axis.last.position_rad;
  }
  EXPECT_TRUE(wrapped) << "the bus position must have wrapped";
  EXPECT_NEAR(b.axis.position_rad * cpr, static_cast<double>(start + 20000), 1e-3);
}

TEST(EthercatDrive, InvalidParametersAreRejected) {
  FakeAxis axis;
  DriveParameters p;
  p.encoder_bits = 0;
  EXPECT_THROW((Drive{p, axis}), std::invalid_argument);
  p = DriveParameters{};
  p.quick_stop_deceleration_rad_s2 = 0.0;
  EXPECT_THROW((Drive{p, axis}), std::invalid_argument);
  p = DriveParameters{};
  p.quick_stop_option = static_cast<QuickStopOption>(1);
  EXPECT_THROW((Drive{p, axis}), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
