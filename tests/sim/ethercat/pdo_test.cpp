// PDO byte layout (little-endian, packed, offsets of pdo.hpp) and encode/decode round trips.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "mrtsltp/sim/ethercat/pdo.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

TEST(EthercatPdo, SizesAreThePackedSumOfTheEntries) {
  EXPECT_EQ(kRxPdoSize, 2u + 4u + 4u + 2u + 1u);
  EXPECT_EQ(kTxPdoSize, 2u + 4u + 4u + 2u + 4u + 1u + 2u);
}

TEST(EthercatPdo, RxPdoByteLayout) {
  RxPdo p;
  p.controlword = 0x120F;
  p.target_position = 0x0A0B0C0D;
  p.velocity_offset = -2;  // 0xFFFFFFFE
  p.torque_offset = -300;  // 0xFED4
  p.modes_of_operation = 8;
  const RxPdoBytes expected = {0x0F, 0x12,              // controlword
                               0x0D, 0x0C, 0x0B, 0x0A,  // target position
                               0xFE, 0xFF, 0xFF, 0xFF,  // velocity offset
                               0xD4, 0xFE,              // torque offset
                               0x08};                   // modes of operation
  EXPECT_EQ(encode(p), expected);
  EXPECT_EQ(decode(expected), p);
}

TEST(EthercatPdo, TxPdoByteLayout) {
  TxPdo p;
  p.statusword = 0x1637;
  p.position_actual = -0x12345678;  // 0xEDCBA988
  p.velocity_actual = 0x7FFFFFFF;
  p.torque_actual = 1000;      // 0x03E8
  p.following_error = -70000;  // 0xFFFEEE90
  p.modes_of_operation_display = -1;
  p.error_code = 0x8611;
  const TxPdoBytes expected = {0x37, 0x16,              // statusword
                               0x88, 0xA9, 0xCB, 0xED,  // position actual
                               0xFF, 0xFF, 0xFF, 0x7F,  // velocity actual
                               0xE8, 0x03,              // torque actual
                               0x90, 0xEE, 0xFE, 0xFF,  // following error
                               0xFF,                    // mode display
                               0x11, 0x86};             // error code
  EXPECT_EQ(encode(p), expected);
  EXPECT_EQ(decode(expected), p);
}

TEST(EthercatPdo, RoundTripsAtTheLimitsAndOnASweep) {
  using L32 = std::numeric_limits<std::int32_t>;
  using L16 = std::numeric_limits<std::int16_t>;
  using L8 = std::numeric_limits<std::int8_t>;
  RxPdo rx{0xFFFF, L32::min(), L32::max(), L16::min(), L8::min()};
  EXPECT_EQ(decode(encode(rx)), rx);
  rx = RxPdo{0, L32::max(), L32::min(), L16::max(), L8::max()};
  EXPECT_EQ(decode(encode(rx)), rx);
  TxPdo tx{0xFFFF, L32::min(), L32::min(), L16::min(), L32::max(), L8::min(), 0xFFFF};
  EXPECT_EQ(decode(encode(tx)), tx);

  std::uint64_t x = 0x243F6A8885A308D3ull;  // a fixed LCG sweep over all bit patterns
  for (int i = 0; i < 2000; ++i) {
    auto next = [&x] { return x = x * 6364136223846793005ull + 1442695040888963407ull; };
    rx = RxPdo{static_cast<std::uint16_t>(next() >> 48), static_cast<std::int32_t>(next() >> 32),
               static_cast<std::int32_t>(next() >> 32), static_cast<std::int16_t>(next() >> 48),
               static_cast<std::int8_t>(next() >> 56)};
    tx = TxPdo{static_cast<std::uint16_t>(next() >> 48), static_cast<std::int32_t>(next() >> 32),
               static_cast<std::int32_t>(next() >> 32),  static_cast<std::int16_t>(next() >> 48),
               static_cast<std::int32_t>(next() >> 32),  static_cast<std::int8_t>(next() >> 56),
               static_cast<std::uint16_t>(next() >> 48)};
    ASSERT_EQ(decode(encode(rx)), rx);
    ASSERT_EQ(decode(encode(tx)), tx);
  }
}

TEST(EthercatPdo, EachEntryOccupiesOnlyItsBytes) {
  // Changing one field changes exactly the bytes the layout gives it.
  const TxPdoBytes base = encode(TxPdo{});
  auto changed = [&base](const TxPdoBytes& b) {
    unsigned mask = 0;
    for (std::size_t i = 0; i < b.size(); ++i) mask |= (b[i] != base[i] ? 1u : 0u) << i;
    return mask;
  };
  TxPdo p;
  p.following_error = -1;
  EXPECT_EQ(changed(encode(p)), 0xFu << 12);
  p = TxPdo{};
  p.error_code = 0xFFFF;
  EXPECT_EQ(changed(encode(p)), 0x3u << 17);
  p = TxPdo{};
  p.modes_of_operation_display = -1;
  EXPECT_EQ(changed(encode(p)), 0x1u << 16);
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
