#include "mrtsltp/report/decimate.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mrtsltp::report {

std::vector<std::size_t> decimateMinMax(const std::vector<double>& y, std::size_t max_points) {
  if (max_points < 4) {
    throw std::invalid_argument("decimateMinMax: max_points must be at least 4, got " +
                                std::to_string(max_points));
  }
  const std::size_t n = y.size();
  std::vector<std::size_t> keep;
  if (n <= max_points) {
    keep.resize(n);
    std::iota(keep.begin(), keep.end(), std::size_t{0});
    return keep;
  }
  const std::size_t interior = n - 2;  // samples 1 .. n-2; the ends are always kept
  const std::size_t buckets = (max_points - 2) / 2;
  keep.reserve(2 + 2 * buckets);
  keep.push_back(0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = 1 + b * interior / buckets;
    const std::size_t end = 1 + (b + 1) * interior / buckets;
    std::size_t lo = begin;
    std::size_t hi = begin;
    for (std::size_t i = begin + 1; i < end; ++i) {
      if (y[i] < y[lo]) {
        lo = i;
      }
      if (y[i] > y[hi]) {
        hi = i;
      }
    }
    keep.push_back(std::min(lo, hi));
    if (lo != hi) {
      keep.push_back(std::max(lo, hi));
    }
  }
  keep.push_back(n - 1);
  return keep;
}

}  // namespace mrtsltp::report
