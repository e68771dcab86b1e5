// Peak-preserving decimation for drawing long signals with a bounded number of points
// (MuJoCo's figures take at most mjMAXLINEPNT = 1000 points per line).
#pragma once

#include <cstddef>
#include <vector>

namespace mrtsltp::report {

// Indices of at most `max_points` samples of `y` (max_points >= 4), increasing: the first and
// the last sample, and in each of (max_points - 2) / 2 buckets of consecutive samples the one with
// the smallest and the one with the largest value. A spike of one sample therefore survives, so a
// limit violation stays visible however long the signal. All indices if y.size() <= max_points.
// Values must be finite (plots check that before decimating).
std::vector<std::size_t> decimateMinMax(const std::vector<double>& y, std::size_t max_points);

}  // namespace mrtsltp::report
