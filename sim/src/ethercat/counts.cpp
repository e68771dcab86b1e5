// Encoder counts and their wrap-around on the bus (see counts.hpp).
#include <cmath>
#include <cstdint>

#include "mrtsltp/sim/ethercat/counts.hpp"

namespace mrtsltp::sim::ethercat {
namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kMaxCounts = 4611686018427387904.0;  // 2^62: far beyond any axis, exact in double
}  // namespace

double counts_per_rad(std::uint32_t encoder_bits, double gear_ratio) {
  return std::ldexp(1.0, static_cast<int>(encoder_bits)) * gear_ratio / kTwoPi;
}

std::int64_t to_counts(double rad, double counts_per_rad) {
  const double counts = rad * counts_per_rad;
  if (!(counts > -kMaxCounts)) return -static_cast<std::int64_t>(kMaxCounts);  // also NaN
  if (counts >= kMaxCounts) return static_cast<std::int64_t>(kMaxCounts);
  return std::llround(counts);
}

double counts_to_rad(std::int64_t counts, double counts_per_rad) {
  return static_cast<double>(counts) / counts_per_rad;
}

std::int32_t wrap_counts(std::int64_t counts) {
  // Unsigned arithmetic is modulo 2^32 by definition; the mapping back to the signed range is
  // spelled out because a narrowing signed conversion is implementation-defined before C++20.
  const std::uint32_t u = static_cast<std::uint32_t>(static_cast<std::uint64_t>(counts));
  return u < 0x80000000u ? static_cast<std::int32_t>(u) : -static_cast<std::int32_t>(~u) - 1;
}

std::int32_t counts_delta(std::int32_t from, std::int32_t to) {
  return wrap_counts(static_cast<std::int64_t>(to) - static_cast<std::int64_t>(from));
}

std::int64_t unwrap_counts(std::int32_t counts, std::int64_t reference) {
  return reference + counts_delta(wrap_counts(reference), counts);
}

}  // namespace mrtsltp::sim::ethercat
