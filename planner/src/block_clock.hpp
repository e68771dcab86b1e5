// When the block being executed started: a sample index plus a remainder under one period, so
// that the time within the block keeps full precision however long the trajectory (t = i T itself
// would lose about 1e-13 s at an hour, a micro-radian's worth in the second differences).
#pragma once

#include <cmath>
#include <cstdint>

namespace mrtsltp::planner {

class BlockClock {
 public:
  explicit BlockClock(double period) : period_(period) {}

  // Time since the block's start at a sample.
  double local_time(std::int64_t sample) const {
    return static_cast<double>(sample - start_sample_) * period_ - start_offset_;
  }
  // The block starts at a sample (from rest, or re-planned there).
  void start_at(std::int64_t sample) {
    start_sample_ = sample;
    start_offset_ = 0;
  }
  // The next block starts `duration` after this one.
  void shift(double duration) {
    start_offset_ += duration;
    const double whole = std::floor(start_offset_ / period_);
    start_sample_ += static_cast<std::int64_t>(whole);
    start_offset_ -= whole * period_;
  }

 private:
  double period_;
  std::int64_t start_sample_ = 0;  // the block starts start_offset_ after this sample
  double start_offset_ = 0;
};

}  // namespace mrtsltp::planner
