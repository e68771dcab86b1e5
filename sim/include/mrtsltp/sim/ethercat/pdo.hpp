// Process data of one CSP drive as it travels in the EtherCAT frame: the fixed PDO mapping below,
// entries packed back to back (no padding), every value little-endian (EtherCAT, ETG.1000.4).
//
// RxPDO (master -> drive), 13 bytes, cf. ETG.6010 "CSP" mapping 0x1600:
//   offset  size  object   entry
//        0     2  0x6040   controlword                    u16
//        2     4  0x607A   target position                i32, counts
//        6     4  0x60B1   velocity offset                i32, counts/s
//       10     2  0x60B2   torque offset                  i16, per mille of rated torque
//       12     1  0x6060   modes of operation             i8
// TxPDO (drive -> master), 19 bytes, cf. 0x1A00:
//        0     2  0x6041   statusword                     u16
//        2     4  0x6064   position actual value          i32, counts
//        6     4  0x606C   velocity actual value          i32, counts/s
//       10     2  0x6077   torque actual value            i16, per mille of rated torque
//       12     4  0x60F4   following error actual value   i32, counts
//       16     1  0x6061   modes of operation display     i8
//       17     2  0x603F   error code                     u16
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace mrtsltp::sim::ethercat {

inline constexpr std::size_t kRxPdoSize = 13;
inline constexpr std::size_t kTxPdoSize = 19;
using RxPdoBytes = std::array<std::uint8_t, kRxPdoSize>;
using TxPdoBytes = std::array<std::uint8_t, kTxPdoSize>;

// Modes of operation (0x6060) values used here.
inline constexpr std::int8_t kModeNone = 0;  // "no mode change / no mode assigned"
inline constexpr std::int8_t kModeCyclicSynchronousPosition = 8;

struct RxPdo {
  std::uint16_t controlword = 0;
  std::int32_t target_position = 0;  // counts, wraps modulo 2^32
  std::int32_t velocity_offset = 0;  // counts/s
  std::int16_t torque_offset = 0;    // per mille of rated torque
  std::int8_t modes_of_operation = 0;
};

struct TxPdo {
  std::uint16_t statusword = 0;
  std::int32_t position_actual = 0;  // counts, wraps modulo 2^32
  std::int32_t velocity_actual = 0;  // counts/s
  std::int16_t torque_actual = 0;    // per mille of rated torque
  std::int32_t following_error = 0;  // counts, position demand - position actual
  std::int8_t modes_of_operation_display = 0;
  std::uint16_t error_code = 0;  // CiA 402 / CiA 301 error code of the active fault, 0 if none
};

bool operator==(const RxPdo& a, const RxPdo& b);
bool operator==(const TxPdo& a, const TxPdo& b);

RxPdoBytes encode(const RxPdo& pdo);
TxPdoBytes encode(const TxPdo& pdo);
RxPdo decode(const RxPdoBytes& bytes);
TxPdo decode(const TxPdoBytes& bytes);

}  // namespace mrtsltp::sim::ethercat
