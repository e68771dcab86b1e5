#include "mrtsltp/report/decimate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace mrtsltp::report {
namespace {

TEST(DecimateMinMax, ShortSignalIsKeptWhole) {
  const std::vector<double> y{3, 1, 4, 1, 5};
  EXPECT_EQ(decimateMinMax(y, 1000), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(decimateMinMax({}, 1000).empty());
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

  const std::vector<std::size_t> keep = decimateMinMax(y, 1000);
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
    const std::vector<std::size_t> keep = decimateMinMax(y, max_points);
    ASSERT_LE(keep.size(), max_points);
    const std::set<std::size_t> kept(keep.begin(), keep.end());
    for (std::size_t s : spikes) {
      EXPECT_TRUE(kept.count(s)) << "spike at " << s << " lost, n=" << n
                                 << " max_points=" << max_points;
    }
  }
}

TEST(DecimateMinMax, RejectsABudgetTooSmallForTheEnds) {
  EXPECT_THROW(decimateMinMax(std::vector<double>(10, 0.0), 3), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::report
