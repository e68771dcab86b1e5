#include "mrtsltp/planner/s_filter.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace mrtsltp::planner {

SFilter::SFilter(int taps, const Eigen::Ref<const Eigen::VectorXd>& initial)
    : taps_(taps), identical_run_(2 * taps - 1) {
  if (taps < 1)
    throw std::invalid_argument("S-filter taps must be >= 1, got " + std::to_string(taps));
  first_ring_.assign(static_cast<std::size_t>(taps), initial);
  second_ring_.assign(static_cast<std::size_t>(taps), initial);
  first_sum_ = initial * taps;
  second_sum_ = first_sum_;
  first_out_ = initial;
  last_input_ = initial;
}

// One moving average of eq. 33: sum += new - oldest. The running sum drifts by rounding, so it is
// recomputed from the ring every m pushes, which keeps the cost O(1) per sample on average.
void SFilter::push_stage(std::vector<Eigen::VectorXd>& ring, Eigen::VectorXd& sum, int& pushes,
                         const Eigen::Ref<const Eigen::VectorXd>& value,
                         Eigen::Ref<Eigen::VectorXd> mean) {
  Eigen::VectorXd& oldest = ring[static_cast<std::size_t>(head_)];
  sum += value - oldest;
  oldest = value;
  if (++pushes == taps_) {
    pushes = 0;
    sum.setZero();
    for (const Eigen::VectorXd& v : ring) sum += v;
  }
  mean = sum / taps_;
}

void SFilter::push(const Eigen::Ref<const Eigen::VectorXd>& input,
                   Eigen::Ref<Eigen::VectorXd> out) {
  identical_run_ = (input.array() == last_input_.array()).all() ? identical_run_ + 1 : 1;
  last_input_ = input;
  push_stage(first_ring_, first_sum_, first_pushes_, input, first_out_);
  push_stage(second_ring_, second_sum_, second_pushes_, first_out_, out);
  head_ = (head_ + 1) % taps_;
  // Once every sample in both stages is the same input, the exact output is that input; the
  // division by m above may differ from it in the last bit, and the end must be exact.
  if (settled()) out = input;
}

Eigen::VectorXd s_filter_jerk_bound(const Eigen::VectorXd& max_acceleration, int taps,
                                    double period) {
  return 2 * max_acceleration / (taps * period);
}

int s_filter_taps_for_jerk(const Eigen::VectorXd& max_acceleration, const Eigen::VectorXd& max_jerk,
                           double period) {
  double taps = 1;
  for (Eigen::Index j = 0; j < max_acceleration.size(); ++j) {
    if (!(max_jerk[j] > 0) || !std::isfinite(max_jerk[j])) {
      throw std::invalid_argument("max jerk of axis " + std::to_string(j + 1) +
                                  " must be a finite number > 0");
    }
    taps = std::max(taps, std::ceil(2 * max_acceleration[j] / (max_jerk[j] * period)));
  }
  if (taps > kMaxSFilterTaps) {
    char needed[32];
    std::snprintf(needed, sizeof needed, taps < 1e15 ? "%.0f" : "%.3g", taps);
    throw std::invalid_argument(std::string("the jerk limit needs ") + needed +
                                " S-filter taps (m = ceil(2 A_max / (J T))), more than " +
                                std::to_string(kMaxSFilterTaps));
  }
  return static_cast<int>(taps);
}

Eigen::VectorXd s_filter_deviation_bound(const Eigen::VectorXd& max_acceleration, int taps,
                                         double period) {
  return max_acceleration * (period * period * (static_cast<double>(taps) * taps - 1) / 12);
}

}  // namespace mrtsltp::planner
