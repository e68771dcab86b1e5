// Peak-preserving decimation for drawing long signals with a bounded number of points
// (MuJoCo's figures take at most mjMAXLINEPNT = 1000 points per line).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace mrtsltp::report {

// Douglas-Peucker over n >= 2 points: which to keep so that every dropped point lies within
// `tolerance` of the chord between its kept neighbours; the first and the last are kept.
// distance(i, a, b) is the distance of point i to the chord from point a to point b.
template <class Distance>
std::vector<bool> douglas_peucker(std::size_t n, double tolerance, Distance distance) {
  std::vector<bool> keep(n, false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, n - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    double worst = -1.0;
    std::size_t worst_i = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = distance(i, first, last);
      if (d > worst) {
        worst = d;
        worst_i = i;
      }
    }
    if (worst > tolerance) {
      keep[worst_i] = true;
      spans.emplace_back(first, worst_i);
      spans.emplace_back(worst_i, last);
    }
  }
  return keep;
}

// Indices of at most `max_points` samples of `y` (max_points >= 4), increasing: the first and
// the last sample, and in each of (max_points - 2) / 2 buckets of consecutive samples the one with
// the smallest and the one with the largest value. A spike of one sample therefore survives, so a
// limit violation stays visible however long the signal. All indices if y.size() <= max_points.
// Values must be finite (plots check that before decimating).
std::vector<std::size_t> decimate_min_max(const std::vector<double>& y, std::size_t max_points);

// The subset of `indices` (increasing, into x and y) whose polyline stays within `tolerance_px`
// of every point they skip, measured in pixels with x_px = x * x_scale and y_px = y * y_scale
// (Douglas-Peucker). Drawn wide, a line strip of sub-pixel segments loses pixels at the joints
// (llvmpipe rasterises each segment on its own), so flat runs show as dotted lines; after this
// they are one segment, while every point that stands out by more than the tolerance, a peak
// included, stays. The first and last index always stay.
std::vector<std::size_t> simplify_in_pixels(const std::vector<double>& x,
                                            const std::vector<double>& y,
                                            const std::vector<std::size_t>& indices, double x_scale,
                                            double y_scale, double tolerance_px);

}  // namespace mrtsltp::report
