#include "mrtsltp/report/render/decimate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace mrtsltp::report {
namespace {

TEST(DecimateMinMax, ShortSignalIsKeptWhole) {
  const std::vector<double> y{3, 1, 4, 1, 5};
  EXPECT_EQ(decimate_min_max(y, 1000), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(decimate_min_max({}, 1000).empty());
}

TEST(DecimateMinMax, LongSignalKeepsTrueMinimumAndMaximum) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> y(1'000'000);
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = std::sin(i * 1e-4) + 0.1 * noise(rng);
  }
  y[123'457] = 42.0;   // a one-sample spike up
  y[876'543] = -17.0;  // and down

  const std::vector<std::size_t> keep = decimate_min_max(y, 1000);
  ASSERT_LE(keep.size(), 1000U);
  ASSERT_GE(keep.size(), 900U);  // the budget is used, not squandered
  EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
  EXPECT_EQ(std::adjacent_find(keep.begin(), keep.end()), keep.end()) << "duplicate index";
  EXPECT_EQ(keep.front(), 0U);
  EXPECT_EQ(keep.back(), y.size() - 1);

  double lo = INFINITY;
  double hi = -INFINITY;
  for (std::size_t i : keep) {
    lo = std::min(lo, y[i]);
    hi = std::max(hi, y[i]);
  }
  EXPECT_EQ(hi, *std::max_element(y.begin(), y.end()));
  EXPECT_EQ(lo, *std::min_element(y.begin(), y.end()));
  EXPECT_EQ(hi, 42.0);
  EXPECT_EQ(lo, -17.0);
}

// Property: every spike survives as long as spikes are farther apart than one bucket.
TEST(DecimateMinMax, EverySeparatedSpikeSurvives) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 50'000 + rng() % 200'000;
    const std::size_t max_points = 100 + rng() % 901;
    const std::size_t bucket = (n - 2) / ((max_points - 2) / 2) + 1;
    std::vector<double> y(n, 0.0);
    std::set<std::size_t> spikes;
    for (std::size_t i = 1 + rng() % bucket; i + 1 < n; i += 2 * bucket + rng() % bucket) {
      y[i] = (spikes.size() % 2 == 0) ? 1.0 + (rng() % 100) : -1.0 - (rng() % 100);
      spikes.insert(i);
    }
    const std::vector<std::size_t> keep = decimate_min_max(y, max_points);
    ASSERT_LE(keep.size(), max_points);
    const std::set<std::size_t> kept(keep.begin(), keep.end());
    for (std::size_t s : spikes) {
      EXPECT_TRUE(kept.count(s)) << "spike at " << s << " lost, n=" << n
                                 << " max_points=" << max_points;
    }
  }
}

TEST(DecimateMinMax, RejectsABudgetTooSmallForTheEnds) {
  EXPECT_THROW(decimate_min_max(std::vector<double>(10, 0.0), 3), std::invalid_argument);
}

// A flat run (noise far below a pixel) becomes one segment; a step and a one-sample spike, a few
// pixels tall, keep the points that make them.
TEST(SimplifyInPixels, FlatRunsCollapseAndPeaksStay) {
  const std::size_t n = 2000;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = i * 0.001;
    y[i] = (i < 1000 ? 1.0 : 2.0) + 1e-9 * ((i * 7919) % 13);  // a step at i = 1000
  }
  y[1500] = 2.5;  // spike
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) {
    all[i] = i;
  }
  // 900 px across 2 s, 300 px across 0..3: the noise is 1e-7 px, the spike 150 px.
  const std::vector<std::size_t> keep = simplify_in_pixels(x, y, all, 450.0, 100.0, 0.25);
  EXPECT_LE(keep.size(), 8U);
  EXPECT_EQ(keep.front(), 0U);
  EXPECT_EQ(keep.back(), n - 1);
  const std::set<std::size_t> kept(keep.begin(), keep.end());
  EXPECT_TRUE(kept.count(1500)) << "the spike was dropped";
  EXPECT_TRUE(kept.count(999) && kept.count(1000)) << "the step was smoothed";
  // Every dropped point lies within the tolerance of the kept polyline.
  for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
    for (std::size_t i = keep[k] + 1; i < keep[k + 1]; ++i) {
      const double s = (x[i] - x[keep[k]]) / (x[keep[k + 1]] - x[keep[k]]);
      const double on_chord = y[keep[k]] + s * (y[keep[k + 1]] - y[keep[k]]);
      EXPECT_LE(std::abs(y[i] - on_chord) * 100.0, 0.25 + 1e-9) << "point " << i;
    }
  }
}

TEST(SimplifyInPixels, ShortInputIsReturnedAsIs) {
  const std::vector<double> x{0, 1}, y{0, 1};
  EXPECT_EQ(simplify_in_pixels(x, y, {0, 1}, 1, 1, 0.25), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace mrtsltp::report
