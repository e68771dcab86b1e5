// Encoder counts: the drive's position unit. The encoder sits on the motor, so a joint angle is
// 2^bits * gear_ratio / (2 pi) counts per rad. On the bus a position is an i32 that wraps modulo
// 2^32 (0x6064 and 0x607A are INTEGER32): a multi-turn axis can cross the wrap, so differences are
// taken modulo 2^32 and the continuous value is rebuilt from a nearby reference.
#pragma once

#include <cstdint>

namespace mrtsltp::sim::ethercat {

double counts_per_rad(std::uint32_t encoder_bits, double gear_ratio);

// The count nearest to `rad`, continuous (not wrapped). Rounding to nearest rather than floor
// keeps the quantisation error within +-0.5 count and makes counts_to_rad() read back exactly;
// for a real encoder the two differ only by where the zero is put. Saturates at +-2^62 counts.
std::int64_t to_counts(double rad, double counts_per_rad);
double counts_to_rad(std::int64_t counts, double counts_per_rad);

// Modulo 2^32 into the i32 range: what a continuous count looks like on the bus.
std::int32_t wrap_counts(std::int64_t counts);
// `to - from` modulo 2^32, in [-2^31, 2^31): correct across the wrap for steps below 2^31.
std::int32_t counts_delta(std::int32_t from, std::int32_t to);
// The continuous count that wraps to `counts` and is nearest to `reference`.
std::int64_t unwrap_counts(std::int32_t counts, std::int64_t reference);

// What a master sends: rad -> nearest count -> wrapped.
inline std::int32_t rad_to_bus_counts(double rad, double counts_per_rad) {
  return wrap_counts(to_counts(rad, counts_per_rad));
}

}  // namespace mrtsltp::sim::ethercat
