// Settling at the end of a run: the rest of the demand, the band, the peak to peak.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mrtsltp/sim/metrics/settling.hpp"

namespace mrtsltp::sim {
namespace {

struct Rows {
  std::vector<double> t;
  std::vector<robot::Vector6d> demand;
  std::vector<Eigen::Vector3d> tool;
};

// The demand moves until rest_row, then stands; the tool rings around its end position with a
// decaying oscillation of the given amplitude and decay time.
Rows ringing(std::size_t n, std::size_t rest_row, double amplitude_mm, double decay_s) {
  Rows r;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 1e-3 * static_cast<double>(k);
    r.t.push_back(t);
    r.demand.push_back(
        robot::Vector6d::Constant(0.001 * static_cast<double>(std::min(k, rest_row))));
    const double after = t - r.t[std::min(k, rest_row)];
    const double x = k < rest_row ? -1.0
                                  : amplitude_mm * std::exp(-after / decay_s) *
                                        std::cos(2 * 3.14159265358979 * 20 * after);
    r.tool.emplace_back(100 + x, 0, 0);
  }
  return r;
}

TEST(Settling, RingingDecaysIntoTheBand) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> amplitude(0.02, 2), decay(0.005, 0.1);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = amplitude(rng), tau = decay(rng);
    const std::size_t rest = 100 + trial;
    const Rows r = ringing(rest + 2000, rest, a, tau);
    const Settling s = settling(r.t, r.demand, r.tool);
    ASSERT_EQ(s.rest_row, rest);
    // Brute force: the last row farther than the band from the final position.
    std::size_t last_out = rest;
    for (std::size_t k = rest; k < r.t.size(); ++k) {
      if ((r.tool[k] - r.tool.back()).norm() > kSettleBandMm) last_out = k + 1;
    }
    ASSERT_EQ(s.settled_row, std::max(last_out, rest)) << trial;
    EXPECT_NEAR(s.settling_time_s, r.t[s.settled_row] - r.t[rest], 1e-12);
    // The envelope decays below the band by a exp(-t / tau) = band.
    EXPECT_LE(s.settling_time_s, tau * std::log(a / kSettleBandMm) + 1e-3) << trial;
    // Peak to peak of a decaying cosine: from +a to the first trough, about 2 a.
    EXPECT_LE(s.residual_vibration_mm, 2 * a + 1e-12);
    // At least from the first crest to the first trough when that is out of the band, else to
    // where it settles.
    const double trough = a * std::exp(-0.025 / tau);
    EXPECT_GE(s.residual_vibration_mm,
              trough > kSettleBandMm ? a + trough - 1e-9 : a - kSettleBandMm)
        << trial;
  }
}

TEST(Settling, AToolAlreadyInTheBandHasSettledAtRest) {
  const Rows r = ringing(500, 200, 0.5 * kSettleBandMm, 1.0);
  const Settling s = settling(r.t, r.demand, r.tool);
  EXPECT_EQ(s.settled_row, 200u);
  EXPECT_EQ(s.settling_time_s, 0.0);
  EXPECT_EQ(s.residual_vibration_mm, 0.0);
}

TEST(Settling, ADemandThatNeverStopsRestsOnlyAtTheLastRow) {
  const Rows r = ringing(300, 300, 1, 0.01);  // moving to the end
  const Settling s = settling(r.t, r.demand, r.tool);
  EXPECT_EQ(s.rest_row, 299u);
  EXPECT_EQ(s.settling_time_s, 0.0);
}

}  // namespace
}  // namespace mrtsltp::sim
