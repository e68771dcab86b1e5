// Wall-time statistics of a repeated operation (the planner's window re-plan) without allocating:
// a log-spaced histogram (1 % wide buckets from 1 ns to 100 s) gives the median to within 1 %,
// and the exact maximum is kept beside it.
#pragma once

#include <array>
#include <cstdint>

namespace mrtsltp::planner {

class DurationStats {
 public:
  void add(double seconds);
  std::uint64_t count() const { return count_; }
  double max_seconds() const { return max_; }
  double total_seconds() const { return total_; }
  // The q-quantile (0 <= q <= 1), as the geometric centre of its bucket; 0 when empty.
  double quantile_seconds(double q) const;

 private:
  static constexpr double kMinSeconds = 1e-9;
  static constexpr int kBucketsPerDecade = 230;  // 10^(1/230) - 1 = 1.0 %
  static constexpr int kDecades = 11;
  std::array<std::uint32_t, kBucketsPerDecade * kDecades + 1> buckets_{};
  std::uint64_t count_ = 0;
  double max_ = 0;
  double total_ = 0;
};

}  // namespace mrtsltp::planner
