// Little-endian packing of the CSP process data (layout in pdo.hpp). Written byte by byte with
// shifts so that the result does not depend on the host's byte order.
#include <cstddef>
#include <cstdint>

#include "mrtsltp/sim/ethercat/pdo.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

// Byte offsets of the entries (pdo.hpp).
constexpr std::size_t kRxControlword = 0, kRxTarget = 2, kRxVelocityOffset = 6,
                      kRxTorqueOffset = 10, kRxMode = 12;
constexpr std::size_t kTxStatusword = 0, kTxPosition = 2, kTxVelocity = 6, kTxTorque = 10,
                      kTxFollowingError = 12, kTxModeDisplay = 16, kTxErrorCode = 17;
static_assert(kRxMode + 1 == kRxPdoSize, "RxPDO entries must fill it exactly");
static_assert(kTxErrorCode + 2 == kTxPdoSize, "TxPDO entries must fill it exactly");

template <typename Unsigned>
void put(std::uint8_t* out, Unsigned value) {
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i) {
    out[i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

template <typename Unsigned>
Unsigned get(const std::uint8_t* in) {
  Unsigned value = 0;
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i) {
    value = static_cast<Unsigned>(value | static_cast<Unsigned>(in[i]) << (8 * i));
  }
  return value;
}

// Two's complement reinterpretation, well defined in both directions (memcpy semantics).
std::uint32_t bits(std::int32_t v) { return static_cast<std::uint32_t>(v); }
std::uint16_t bits(std::int16_t v) { return static_cast<std::uint16_t>(v); }
std::uint8_t bits(std::int8_t v) { return static_cast<std::uint8_t>(v); }
std::int32_t as_i32(std::uint32_t u) {
  return u < 0x80000000u ? static_cast<std::int32_t>(u) : -static_cast<std::int32_t>(~u) - 1;
}
std::int16_t as_i16(std::uint16_t u) {
  const int v = u < 0x8000u ? static_cast<int>(u) : static_cast<int>(u) - 0x10000;
  return static_cast<std::int16_t>(v);
}
std::int8_t as_i8(std::uint8_t u) {
  return static_cast<std::int8_t>(u < 0x80u ? static_cast<int>(u) : static_cast<int>(u) - 0x100);
}

}  // namespace

bool operator==(const RxPdo& a, const RxPdo& b) {
  return a.controlword == b.controlword && a.target_position == b.target_position &&
         a.velocity_offset == b.velocity_offset && a.torque_offset == b.torque_offset &&
         a.modes_of_operation == b.modes_of_operation;
}

bool operator==(const TxPdo& a, const TxPdo& b) {
  return a.statusword == b.statusword && a.position_actual == b.position_actual &&
         a.velocity_actual == b.velocity_actual && a.torque_actual == b.torque_actual &&
         a.following_error == b.following_error &&
         a.modes_of_operation_display == b.modes_of_operation_display &&
         a.error_code == b.error_code;
}

RxPdoBytes encode(const RxPdo& pdo) {
  RxPdoBytes b{};
  put(&b[kRxControlword], pdo.controlword);
  put(&b[kRxTarget], bits(pdo.target_position));
  put(&b[kRxVelocityOffset], bits(pdo.velocity_offset));
  put(&b[kRxTorqueOffset], bits(pdo.torque_offset));
  put(&b[kRxMode], bits(pdo.modes_of_operation));
  return b;
}

TxPdoBytes encode(const TxPdo& pdo) {
  TxPdoBytes b{};
  put(&b[kTxStatusword], pdo.statusword);
  put(&b[kTxPosition], bits(pdo.position_actual));
  put(&b[kTxVelocity], bits(pdo.velocity_actual));
  put(&b[kTxTorque], bits(pdo.torque_actual));
  put(&b[kTxFollowingError], bits(pdo.following_error));
  put(&b[kTxModeDisplay], bits(pdo.modes_of_operation_display));
  put(&b[kTxErrorCode], pdo.error_code);
  return b;
}

RxPdo decode(const RxPdoBytes& b) {
  RxPdo pdo;
  pdo.controlword = get<std::uint16_t>(&b[kRxControlword]);
  pdo.target_position = as_i32(get<std::uint32_t>(&b[kRxTarget]));
  pdo.velocity_offset = as_i32(get<std::uint32_t>(&b[kRxVelocityOffset]));
  pdo.torque_offset = as_i16(get<std::uint16_t>(&b[kRxTorqueOffset]));
  pdo.modes_of_operation = as_i8(get<std::uint8_t>(&b[kRxMode]));
  return pdo;
}

TxPdo decode(const TxPdoBytes& b) {
  TxPdo pdo;
  pdo.statusword = get<std::uint16_t>(&b[kTxStatusword]);
  pdo.position_actual = as_i32(get<std::uint32_t>(&b[kTxPosition]));
  pdo.velocity_actual = as_i32(get<std::uint32_t>(&b[kTxVelocity]));
  pdo.torque_actual = as_i16(get<std::uint16_t>(&b[kTxTorque]));
  pdo.following_error = as_i32(get<std::uint32_t>(&b[kTxFollowingError]));
  pdo.modes_of_operation_display = as_i8(get<std::uint8_t>(&b[kTxModeDisplay]));
  pdo.error_code = get<std::uint16_t>(&b[kTxErrorCode]);
  return pdo;
}

}  // namespace mrtsltp::sim::ethercat
