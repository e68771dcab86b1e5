// Encoder counts: scale, quantisation, and the i32 wrap-around of bus positions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "mrtsltp/sim/ethercat/counts.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t k2p31 = std::int64_t{1} << 31;
constexpr std::int64_t k2p32 = std::int64_t{1} << 32;

TEST(EthercatCounts, ScaleIsEncoderCountsTimesGearPerJointRevolution) {
  // 20 bit on the motor, gear 100: one joint revolution is 100 * 2^20 counts.
  const double cpr = counts_per_rad(20, 100.0);
  EXPECT_DOUBLE_EQ(cpr * 2.0 * kPi, 104857600.0);
  EXPECT_EQ(to_counts(2.0 * kPi, cpr), 104857600);
  EXPECT_DOUBLE_EQ(counts_per_rad(12, 1.0) * 2.0 * kPi, 4096.0);
}

TEST(EthercatCounts, QuantisationIsHalfACountAndDependsOnResolution) {
  for (std::uint32_t bits : {12u, 16u, 20u}) {
    const double cpr = counts_per_rad(bits, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i) {
      const double rad = -3.0 + 6.0 * i / 9999.0 + 1e-7 * i;
      const double back = counts_to_rad(to_counts(rad, cpr), cpr);
      worst = std::max(worst, std::abs(back - rad));
    }
    const double half_count = 0.5 / cpr;
    EXPECT_LE(worst, half_count * (1 + 1e-9)) << bits << " bit";
    EXPECT_GT(worst, 0.9 * half_count) << bits << " bit: the quantisation must be visible";
  }
  // Two angles within one count read the same; one count apart they do not.
  const double cpr = counts_per_rad(20, 100.0);
  const double centre = counts_to_rad(16688000, cpr);
  EXPECT_EQ(to_counts(centre + 0.3 / cpr, cpr), 16688000);
  EXPECT_EQ(to_counts(centre - 0.3 / cpr, cpr), 16688000);
  EXPECT_EQ(to_counts(centre + 1.0 / cpr, cpr), 16688001);
}

TEST(EthercatCounts, ExactCountsReadBackExactly) {
  const double cpr = counts_per_rad(20, 100.0);
  const std::int64_t values[] = {0, 1, -1, 123456789, -987654321, k2p31 - 1, -k2p31, 5 * k2p32 + 7};
  for (std::int64_t c : values) {
    EXPECT_EQ(to_counts(counts_to_rad(c, cpr), cpr), c);
  }
}

TEST(EthercatCounts, WrapIsModulo2To32IntoTheI32Range) {
  EXPECT_EQ(wrap_counts(0), 0);
  EXPECT_EQ(wrap_counts(k2p31 - 1), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(wrap_counts(k2p31), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(wrap_counts(-k2p31 - 1), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(wrap_counts(k2p32 + 5), 5);
  EXPECT_EQ(wrap_counts(-k2p32 - 5), -5);
  EXPECT_EQ(wrap_counts(3 * k2p32 - 2), -2);
}

TEST(EthercatCounts, DeltaAcrossTheWrapIsTheShortStep) {
  const std::int32_t max = std::numeric_limits<std::int32_t>::max();
  const std::int32_t min = std::numeric_limits<std::int32_t>::min();
  EXPECT_EQ(counts_delta(max - 9, min + 10), 20);   // forwards across +2^31
  EXPECT_EQ(counts_delta(min + 10, max - 9), -20);  // backwards
  EXPECT_EQ(counts_delta(-5, 7), 12);
  EXPECT_EQ(counts_delta(1000, -1000), -2000);
}

TEST(EthercatCounts, UnwrapRebuildsAContinuousPositionAcrossTheWrap) {
  // An axis turning through the i32 wrap: the bus values jump by 2^32, the rebuilt ones do not.
  const double cpr = counts_per_rad(20, 100.0);
  const double start = counts_to_rad(k2p31 - 50000, cpr);
  std::int64_t continuous = to_counts(start, cpr);
  bool crossed = false;
  for (int k = 0; k < 100; ++k) {
    const double rad = start + k * 1000.0 / cpr;  // 1000 counts per step
    const std::int32_t bus = rad_to_bus_counts(rad, cpr);
    crossed = crossed || bus < 0;
    const std::int64_t rebuilt = unwrap_counts(bus, continuous);
    EXPECT_EQ(rebuilt, to_counts(rad, cpr));
    continuous = rebuilt;
  }
  EXPECT_TRUE(crossed) << "the test must cross the wrap";
  EXPECT_GT(continuous, k2p31);
}

TEST(EthercatCounts, SaturatesFarOutsideTheRange) {
  const double cpr = counts_per_rad(20, 100.0);
  EXPECT_EQ(to_counts(1e300, cpr), std::int64_t{1} << 62);
  EXPECT_EQ(to_counts(-1e300, cpr), -(std::int64_t{1} << 62));
  EXPECT_EQ(to_counts(std::nan(""), cpr), -(std::int64_t{1} << 62));
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
