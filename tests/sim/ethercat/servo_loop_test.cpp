// The drive's servo loops (sim/ethercat/servo_loop) on a rigid inertia integrated here, without
// MuJoCo: the interpolated reference, step and ramp responses, the integral against a constant
// load, the one saturation and its anti-windup, the torque-limit flag.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "mrtsltp/sim/ethercat/counts.hpp"
#include "mrtsltp/sim/ethercat/servo_loop.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

constexpr double kCycle = 0.001;
constexpr double kPi = 3.14159265358979323846;
const double kCountsPerRad = counts_per_rad(20, 100.0);

// A rigid inertia with viscous friction and a constant load torque, integrated with ten
// semi-implicit Euler steps per servo step (the torque held over the servo step, as a drive's
// PWM holds it).
struct Inertia {
  double inertia = 1.0, viscous = 0.0, load = 0.0;
  double q = 0.0, v = 0.0;
  bool blocked = false;
  void advance(double torque, double h) {
    if (blocked) {
      v = 0.0;
      return;
    }
    for (int i = 0; i < 10; ++i) {
      v += (torque - viscous * v - load) / inertia * (h / 10);
      q += v * (h / 10);
    }
  }
  std::int64_t counts() const { return to_counts(q, kCountsPerRad); }
};

struct Rig {
  Rig(const ServoGains& gains, double inertia, double limit = 1e6)
      : loop(gains, kCycle, inertia, kCountsPerRad), limit(limit) {
    plant.inertia = inertia;
    loop.start(plant.counts());
  }
  // One bus cycle towards `target` with velocity feedforward `v_ff`.
  void cycle(double target, double v_ff = 0.0, double torque_offset = 0.0) {
    loop.set_demand({target, v_ff, torque_offset, limit});
    for (int s = 0; s < loop.steps_per_cycle(); ++s) {
      const double torque = loop.step(plant.counts());
      max_torque = std::max(max_torque, std::abs(torque));
      max_demand = std::max(max_demand, std::abs(loop.torque_demand_nm()));
      plant.advance(torque, loop.step_time_s());
    }
  }
  ServoLoop loop;
  Inertia plant;
  double limit;
  double max_torque = 0.0, max_demand = 0.0;
};

ServoGains step_gains() {
  ServoGains g;
  g.torque_feedforward = false;  // a step target has an infinite acceleration
  return g;
}

TEST(ServoLoop, ReferenceIsInterpolatedForEachSampleInstant) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> target(-3.0, 3.0);
  for (const double rate : {1000.0, 2000.0, 4000.0, 8000.0}) {
    ServoGains g;
    g.loop_rate_hz = rate;
    g.velocity_bandwidth_hz = rate / 20;  // the fastest loop the rate allows
    g.position_gain_1_s = 2 * kPi * g.velocity_bandwidth_hz / 5;
    ServoLoop loop(g, kCycle, 0.5, kCountsPerRad);
    loop.start(0);
    double previous = 0.0;
    for (int k = 0; k < 50; ++k) {
      const double next = target(rng);
      loop.set_demand({next, 0.0, 0.0, 100.0});
      for (int s = 0; s < loop.steps_per_cycle(); ++s) {
        loop.step(0);
        // At SYNC0 (s = 0) the reference is the previous target; it reaches `next` at the next.
        EXPECT_NEAR(loop.reference_rad(), previous + (next - previous) * s / loop.steps_per_cycle(),
                    1e-12);
      }
      previous = next;
    }
  }
}

TEST(ServoLoop, StepResponsesSettleWithBoundedOvershoot) {
  // The cascade is designed well damped (Kp = 2 pi f_v / 5, the integral corner a decade below
  // f_v): over random inertias and steps, at most 25 % overshoot and within 1 % of the step after
  // 100 ms (12 position-loop time constants 1 / Kp).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> inertia(0.001, 5.0), magnitude(1e-3, 0.05);
  for (int trial = 0; trial < 40; ++trial) {
    const double step = (trial % 2 ? 1 : -1) * magnitude(rng);
    Rig rig(step_gains(), inertia(rng));
    double overshoot = 0.0;
    for (int k = 0; k < 100; ++k) {
      rig.cycle(step);
      overshoot = std::max(overshoot, (rig.plant.q - step) / step);
    }
    EXPECT_LE(overshoot, 0.25) << "trial " << trial;
    EXPECT_LE(std::abs(rig.plant.q - step), 0.01 * std::abs(step)) << "trial " << trial;
  }
}

TEST(ServoLoop, RampLagsByTheFeedforwardDeficitOverKp) {
  // On a ramp at v the velocity loop's integral takes the error to zero, so v = Kp e + k_vff v:
  // the following error is (1 - k_vff) v / Kp.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(-4.0, 4.0), gain(0.0, 1.0), inertia(0.01, 3.0);
  for (int trial = 0; trial < 30; ++trial) {
    ServoGains g;
    g.velocity_feedforward_gain = gain(rng);
    const double v = speed(rng);
    Rig rig(g, inertia(rng));
    rig.plant.viscous = 0.5;  // friction too: the integral carries it
    double target = 0.0;
    for (int k = 0; k < 600; ++k) rig.cycle(target += v * kCycle, v);
    // After the cycle the plant is at the next SYNC0, where the reference has reached `target`.
    const double error = target - rig.plant.q;
    const double expected = (1 - g.velocity_feedforward_gain) * v / g.position_gain_1_s;
    EXPECT_NEAR(error, expected, 0.01 * std::abs(expected) + 2e-6) << "trial " << trial;
  }
}

TEST(ServoLoop, IntegralRemovesTheStaticErrorOfAConstantLoad) {
  Rig rig(step_gains(), 2.0);
  rig.plant.load = 40.0;  // Nm, gravity on a shoulder
  for (int k = 0; k < 800; ++k) rig.cycle(0.0);
  EXPECT_LE(std::abs(rig.plant.q), 3.0 / kCountsPerRad);  // a few counts: the quantisation
  EXPECT_NEAR(rig.loop.torque_nm(), 40.0, 0.01);
}

TEST(ServoLoop, TotalTorqueNeverExceedsTheLimitAndTheFlagReadsIt) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> target(-0.5, 0.5), offset(-80.0, 80.0), limit(1.0, 50.0);
  for (int trial = 0; trial < 20; ++trial) {
    Rig rig(ServoGains{}, 0.3, limit(rng));
    for (int k = 0; k < 200; ++k) {
      // Random jumps with a random feedforward and torque offset, often beyond the limit.
      rig.loop.set_demand({target(rng), 50 * target(rng), offset(rng), rig.limit});
      for (int s = 0; s < rig.loop.steps_per_cycle(); ++s) {
        const double torque = rig.loop.step(rig.plant.counts());
        ASSERT_LE(std::abs(torque), rig.limit);
        ASSERT_LE(std::abs(rig.loop.torque_demand_nm()), rig.limit);
        EXPECT_EQ(rig.loop.at_torque_limit(), std::abs(rig.loop.torque_demand_nm()) == rig.limit);
        rig.plant.advance(torque, rig.loop.step_time_s());
      }
    }
  }
  // A small move stays clear of the limit: the flag is off.
  Rig calm(ServoGains{}, 0.3, 50.0);
  for (int k = 0; k < 100; ++k) {
    calm.cycle(1e-4 * k, 0.1);
    EXPECT_FALSE(calm.loop.at_torque_limit());
  }
}

TEST(ServoLoop, AntiWindupReleasesTheTorqueAtOnceAfterASaturation) {
  // A blocked axis 10 mrad from its target for 0.5 s: the torque sits on the limit. Integrating
  // the velocity error all that time would leave Kv * integral / T_i, about 1e4 Nm here, to
  // unwind for seconds; frozen, the torque drops as soon as the target is where the axis is.
  const double limit = 20.0;
  Rig rig(step_gains(), 0.5, limit);
  rig.plant.blocked = true;
  for (int k = 0; k < 500; ++k) rig.cycle(0.01);
  EXPECT_TRUE(rig.loop.at_torque_limit());
  rig.plant.blocked = false;
  rig.cycle(rig.plant.q);
  for (int k = 0; k < 5; ++k) rig.cycle(rig.plant.q);
  EXPECT_LT(std::abs(rig.loop.torque_nm()), 0.2 * limit);
  EXPECT_FALSE(rig.loop.at_torque_limit());
  // And the axis does not run away once released.
  for (int k = 0; k < 200; ++k) rig.cycle(0.0);
  EXPECT_LT(std::abs(rig.plant.q), 1e-4);
}

TEST(ServoLoop, TorqueFeedforwardCutsTheErrorOfAnAcceleration) {
  // A smooth move (a cosine of 0.2 rad in 0.2 s): J a ahead of the velocity loop supplies the
  // torque the loop would otherwise need an error for. It cannot remove it all: the acceleration
  // is known once per cycle, from the change of the interpolation's slope, so it acts half a cycle
  // late, and the velocity estimate from counts lags by half a step. At least a quarter of the
  // error goes.
  const auto run = [](bool torque_feedforward) {
    ServoGains g;
    g.velocity_feedforward_gain = 1.0;
    g.torque_feedforward = torque_feedforward;
    Rig rig(g, 1.5);
    double worst = 0.0, previous = 0.0;
    for (int k = 1; k <= 300; ++k) {
      const double t = std::min(k * kCycle, 0.2);
      const double target = 0.1 * (1 - std::cos(kPi * t / 0.2));
      rig.cycle(target, (target - previous) / kCycle);
      worst = std::max(worst, std::abs(target - rig.plant.q));  // at the SYNC0 `target` is due
      previous = target;
    }
    return worst;
  };
  EXPECT_LT(run(true), 0.75 * run(false));
}

TEST(ServoLoop, TheTorqueOffsetIsAddedToTheTorqueWithinTheOneSaturation) {
  // 0x60B2 (CycleDemand::torque_offset_nm, the drive's use_torque_offset) on a held axis at its
  // target: no position or velocity error and no acceleration, so the loop's torque is the offset
  // alone, from the first step; the current loop then brings the motor torque to it. Beyond the
  // limit the one saturation clips it and the flag says so.
  std::mt19937 rng(60);
  std::uniform_real_distribution<double> fraction(-1.5, 1.5);
  const double limit = 40.0;
  for (int trial = 0; trial < 200; ++trial) {
    const double offset = fraction(rng) * limit;
    Rig rig(ServoGains{}, 0.5, limit);
    rig.plant.blocked = true;
    rig.cycle(0.0, 0.0, offset);
    const double expected = std::clamp(offset, -limit, limit);
    ASSERT_DOUBLE_EQ(rig.loop.torque_demand_nm(), expected) << "offset " << offset;
    EXPECT_EQ(rig.loop.at_torque_limit(), std::abs(offset) >= limit) << "offset " << offset;
    for (int c = 0; c < 20; ++c) rig.cycle(0.0, 0.0, offset);
    EXPECT_NEAR(rig.loop.torque_nm(), expected, 1e-9 * limit) << "offset " << offset;
  }
}

TEST(ServoLoop, RejectsGainsThatCannotWork) {
  const auto make = [](const ServoGains& g) { ServoLoop(g, kCycle, 1.0, kCountsPerRad); };
  ServoGains g;
  EXPECT_NO_THROW(make(g));
  g.loop_rate_hz = 2500;  // not a whole number of steps per 1 ms cycle
  EXPECT_THROW(make(g), std::invalid_argument);
  g = {};
  g.velocity_bandwidth_hz = 101;  // above rate / 20
  EXPECT_THROW(make(g), std::invalid_argument);
  g = {};
  g.position_gain_1_s = 2 * kPi * 100 * 1.01;  // faster than the velocity loop
  EXPECT_THROW(make(g), std::invalid_argument);
  g = {};
  g.velocity_feedforward_gain = 1.01;
  EXPECT_THROW(make(g), std::invalid_argument);
  g = {};
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    g.current_bandwidth_hz = bad;
    EXPECT_THROW(make(g), std::invalid_argument);
  }
  EXPECT_THROW(ServoLoop(ServoGains{}, kCycle, 0.0, kCountsPerRad), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
