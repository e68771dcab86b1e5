#include "mrtsltp/planner/duration_stats.hpp"

#include <algorithm>
#include <cmath>

namespace mrtsltp::planner {

void DurationStats::add(double seconds) {
  const double clamped = std::max(seconds, kMinSeconds);
  const int bucket =
      std::min(static_cast<int>(buckets_.size()) - 1,
               static_cast<int>(std::log10(clamped / kMinSeconds) * kBucketsPerDecade));
  ++buckets_[static_cast<std::size_t>(bucket)];
  ++count_;
  total_ += seconds;
  max_ = std::max(max_, seconds);
}

double DurationStats::quantile_seconds(double q) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * count_));
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < buckets_.size(); ++b) {
    seen += buckets_[b];
    if (seen >= std::max<std::uint64_t>(rank, 1)) {
      const double centre = (static_cast<double>(b) + 0.5) / kBucketsPerDecade;
      return std::min(kMinSeconds * std::pow(10.0, centre), max_);
    }
  }
  return max_;
}

}  // namespace mrtsltp::planner
