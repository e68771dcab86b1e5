#include "mrtsltp/report/render/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mrtsltp::report {

std::vector<std::size_t> decimate_min_max(const std::vector<double>& y, std::size_t max_points) {
  if (max_points < 4) {
    throw std::invalid_argument("decimate_min_max: max_points must be at least 4, got " +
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

std::vector<std::size_t> simplify_in_pixels(const std::vector<double>& x,
                                            const std::vector<double>& y,
                                            const std::vector<std::size_t>& indices, double x_scale,
                                            double y_scale, double tolerance_px) {
  const std::size_t n = indices.size();
  if (n <= 2) {
    return indices;
  }
  auto px = [&](std::size_t k) { return x[indices[k]] * x_scale; };
  auto py = [&](std::size_t k) { return y[indices[k]] * y_scale; };
  // Distance to the chord's line; to its start point if the chord has no length.
  const std::vector<bool> keep =
      douglas_peucker(n, tolerance_px, [&](std::size_t k, std::size_t first, std::size_t last) {
        const double dx = px(last) - px(first), dy = py(last) - py(first);
        const double ex = px(k) - px(first), ey = py(k) - py(first);
        const double len = std::hypot(dx, dy);
        return len > 0.0 ? std::abs(ex * dy - ey * dx) / len : std::hypot(ex, ey);
      });
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k) {
    if (keep[k]) {
      out.push_back(indices[k]);
    }
  }
  return out;
}

}  // namespace mrtsltp::report
