// The two figures of a threshold message read differently exactly when they differ, and stay at
// six significant digits when that is enough.
#include "mrtsltp/sim/metrics/distinct_numbers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

namespace mrtsltp::sim {
namespace {

TEST(DistinctNumbers, SixDigitsWhenTheyAreEnough) {
  EXPECT_EQ(distinct_numbers(0.0201, 0.02),
            std::make_pair(std::string("0.0201"), std::string("0.02")));
  EXPECT_EQ(distinct_numbers(1.5, 1.5), std::make_pair(std::string("1.5"), std::string("1.5")));
  EXPECT_EQ(distinct_numbers(1.0 / 3, 1.0 / 3).first, "0.333333");
}

TEST(DistinctNumbers, AnExcessOfOneInABillionReadsAsTwoNumbers) {
  EXPECT_EQ(distinct_numbers(1 + 1e-9, 1),
            std::make_pair(std::string("1.000000001"), std::string("1")));
  const auto [value, limit] = distinct_numbers(0.02 * (1 + 1e-9), 0.02);
  EXPECT_NE(value, limit);
  EXPECT_EQ(limit, "0.02");
}

TEST(DistinctNumbers, AdjacentDoublesReadDifferentlyAndParseBackInOrder) {
  const double one = 1;
  const auto [above, at] = distinct_numbers(std::nextafter(one, 2.0), one);
  EXPECT_NE(above, at);
  EXPECT_GT(std::strtod(above.c_str(), nullptr), std::strtod(at.c_str(), nullptr));
}

TEST(DistinctNumbers, NotFiniteIsPrintedAsIs) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(distinct_numbers(inf, 1).first, "inf");
  EXPECT_EQ(distinct_numbers(std::nan(""), 1).second, "1");
}

// Over many random pairs, from adjacent doubles to far apart: different values give different
// texts, which parse back in the same order, and equal values give equal texts.
TEST(DistinctNumbers, TextsDifferExactlyWhenTheValuesDo) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> exponent(-12, 12), gap(-17, 0);
  std::uniform_int_distribution<int> sign(0, 1);
  for (int i = 0; i < 20000; ++i) {
    const double a = (sign(rng) ? 1 : -1) * std::pow(10.0, exponent(rng));
    double b = a * (1 + (sign(rng) ? 1 : -1) * std::pow(10.0, gap(rng)));
    if (i % 10 == 0) b = std::nextafter(a, sign(rng) ? 1e300 : -1e300);
    if (i % 10 == 1) b = a;
    const auto [ta, tb] = distinct_numbers(a, b);
    const double pa = std::strtod(ta.c_str(), nullptr), pb = std::strtod(tb.c_str(), nullptr);
    if (a == b) {
      EXPECT_EQ(ta, tb);
      continue;
    }
    ASSERT_NE(ta, tb) << a << " " << b;
    EXPECT_EQ(a < b, pa < pb) << ta << " " << tb;
  }
}

}  // namespace
}  // namespace mrtsltp::sim
