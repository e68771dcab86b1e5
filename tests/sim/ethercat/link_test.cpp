// The wire: transport delay, scheduled and random loss, jitter and the newest-wins rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "mrtsltp/sim/ethercat/link.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

// Per cycle: the sent cycle of the frame that arrived at the drives and of the one received by
// the master (-1 if none).
struct Trace {
  std::vector<std::int64_t> arrived, received;
};

Trace run(const BusParameters& p, int cycles) {
  Link link(p, 1);
  Trace t;
  for (int c = 0; c < cycles; ++c) {
    link.send(c);
    const Frame* a = link.arrive(c);
    t.arrived.push_back(a != nullptr ? static_cast<std::int64_t>(a->sent_cycle) : -1);
    const Frame* r = link.receive(c);
    t.received.push_back(r != nullptr ? static_cast<std::int64_t>(r->sent_cycle) : -1);
  }
  return t;
}

TEST(EthercatLink, DelayShiftsEachDirectionByWholeCycles) {
  BusParameters p;
  p.output_delay_cycles = 2;
  p.input_delay_cycles = 3;
  const Trace t = run(p, 50);
  for (int c = 0; c < 50; ++c) {
    EXPECT_EQ(t.arrived[c], c >= 2 ? c - 2 : -1) << "cycle " << c;
    EXPECT_EQ(t.received[c], c >= 5 ? c - 5 : -1) << "cycle " << c;
  }
}

TEST(EthercatLink, ZeroDelayDeliversWithinTheCycle) {
  BusParameters p;
  p.output_delay_cycles = 0;
  p.input_delay_cycles = 0;
  const Trace t = run(p, 10);
  for (int c = 0; c < 10; ++c) {
    EXPECT_EQ(t.arrived[c], c);
    EXPECT_EQ(t.received[c], c);
  }
}

TEST(EthercatLink, ScheduledLossesDropBothDirections) {
  BusParameters p;
  p.output_delay_cycles = 1;
  p.input_delay_cycles = 1;
  p.lost_cycles = {12, 4, 5};  // unsorted on purpose
  const Trace t = run(p, 20);
  for (int c = 1; c < 20; ++c) {
    const bool lost = c - 1 == 4 || c - 1 == 5 || c - 1 == 12;
    EXPECT_EQ(t.arrived[c], lost ? -1 : c - 1) << "cycle " << c;
  }
  for (int c = 2; c < 20; ++c) {
    const bool lost = c - 2 == 4 || c - 2 == 5 || c - 2 == 12;
    EXPECT_EQ(t.received[c], lost ? -1 : c - 2) << "cycle " << c;
  }
}

TEST(EthercatLink, RandomLossHasTheConfiguredRateAndIsSeeded) {
  BusParameters p;
  p.loss_probability = 0.1;
  p.seed = 42;
  const int n = 20000;
  const Trace a = run(p, n);
  int lost = 0;
  for (int c = 1; c < n; ++c) lost += a.arrived[c] < 0 ? 1 : 0;
  const double rate = static_cast<double>(lost) / (n - 1);
  const double sigma = std::sqrt(0.1 * 0.9 / (n - 1));
  EXPECT_NEAR(rate, 0.1, 5 * sigma);
  EXPECT_EQ(run(p, n).arrived, a.arrived);  // same seed, same losses
  p.seed = 43;
  EXPECT_NE(run(p, n).arrived, a.arrived);
}

TEST(EthercatLink, AlwaysLateFramesAddOneCycleOnTheWayOut) {
  BusParameters p;
  p.output_delay_cycles = 0;
  p.input_delay_cycles = 2;
  p.jitter_probability = 1.0;
  const Trace t = run(p, 20);
  for (int c = 0; c < 20; ++c) {
    EXPECT_EQ(t.arrived[c], c >= 1 ? c - 1 : -1);
    EXPECT_EQ(t.received[c], c >= 3 ? c - 3 : -1);
  }
}

TEST(EthercatLink, ALateFrameIsSupersededByTheNextOnTimeOne) {
  BusParameters p;
  p.output_delay_cycles = 1;
  p.input_delay_cycles = 1;
  p.late_cycles = {10, 20, 21};
  const Trace t = run(p, 30);
  // Frame 10 is late: nothing reaches the drives in cycle 11; in cycle 12 frames 10 and 11 arrive
  // together and the drives keep 11. Frame 10 is never processed, so it never comes back.
  EXPECT_EQ(t.arrived[10], 9);
  EXPECT_EQ(t.arrived[11], -1);
  EXPECT_EQ(t.arrived[12], 11);
  EXPECT_EQ(t.received[12], -1);
  EXPECT_EQ(t.received[13], 11);
  // Frames 20 and 21 late: 20 arrives alone in 22 (kept), 21 and 22 together in 23 (22 kept).
  EXPECT_EQ(t.arrived[21], -1);
  EXPECT_EQ(t.arrived[22], 20);
  EXPECT_EQ(t.arrived[23], 22);
  EXPECT_EQ(t.received[23], 20);
  EXPECT_EQ(t.received[24], 22);
}

TEST(EthercatLink, JitterLeavesGapsAndTheNewestFrameWins) {
  BusParameters p;
  p.output_delay_cycles = 1;
  p.input_delay_cycles = 1;
  p.jitter_probability = 0.3;
  p.seed = 3;
  const int n = 5000;
  const Trace t = run(p, n);
  int gaps = 0, superseded = 0;
  std::int64_t last = -1;
  for (int c = 2; c < n; ++c) {
    if (t.arrived[c] < 0) {
      ++gaps;
      continue;
    }
    // One or two cycles on the way; the newest of the frames arriving together is kept, so the
    // sequence of kept frames only moves forward.
    EXPECT_TRUE(t.arrived[c] == c - 1 || t.arrived[c] == c - 2) << "cycle " << c;
    EXPECT_GT(t.arrived[c], last);
    superseded += static_cast<int>(t.arrived[c] - last - 1);
    last = t.arrived[c];
    if (c + 1 < n) {
      EXPECT_EQ(t.received[c + 1], t.arrived[c]);  // back one cycle later
    }
  }
  // A frame is late with p = 0.3; a gap needs this frame late and the previous on time.
  EXPECT_NEAR(static_cast<double>(gaps) / (n - 2), 0.3 * 0.7, 0.03);
  EXPECT_GT(superseded, 0);
}

TEST(EthercatLink, InvalidParametersAreRejected) {
  BusParameters p;
  p.loss_probability = 1.5;
  EXPECT_THROW((Link{p, 1}), std::invalid_argument);
  p = BusParameters{};
  p.output_delay_cycles = 100000;
  EXPECT_THROW((Link{p, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
