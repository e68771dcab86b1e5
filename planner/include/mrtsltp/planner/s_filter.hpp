// The S-type digital filter of section 4.1: two moving-average ("linear-type") filters of m taps in
// series, H_s(z) = H_L(z)^2 with H_L(z) = (1/m) (1 - z^-m) / (1 - z^-1) (eq. 31-33), applied to the
// sampled positions of every axis. It turns the planner's trapezoidal velocity into an S-shaped
// one.
//
// Properties (derived, and tested in tests/planner/s_filter_test.cpp):
//   - unity DC gain; the output is a convex combination of the last 2m - 1 inputs, so finite-
//     difference velocity and acceleration bounds of the input hold for the output;
//   - the delay is m - 1 samples and the output settles 2 (m - 1) samples after the input does;
//     then it equals the input exactly (bit for bit: see push());
//   - jerk: the third difference of the output is (1/m) H_L applied to a_k - a_{k-m}, so with
//     |a_j| <= A_max^j the jerk is at most 2 A_max^j / (m T) (jerk_bound below);
//   - cutting corners: the output differs from the input delayed by m - 1 samples by at most
//     A_max^j T^2 (m^2 - 1) / 12 per axis (the kernel is symmetric, so the linear part cancels and
//     what is left is A/2 times the kernel's variance (m^2 - 1) / 6 in samples^2).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mrtsltp::planner {

// The most taps per stage the tools accept (`plan --filter-taps` and `--max-jerk`, a scenario's
// planner.filter_taps): each tap delays the trajectory by one period, and 10000 of them (10 s at
// 1 ms) is no filter any more.
constexpr int kMaxSFilterTaps = 10'000;

class SFilter {
 public:
  // m = taps per stage (>= 1; m = 1 passes the input through). `initial` fills the history, so
  // the output starts at rest there.
  SFilter(int taps, const Eigen::Ref<const Eigen::VectorXd>& initial);

  int taps() const { return taps_; }
  int delay_samples() const { return taps_ - 1; }
  // Filters one input sample into `out`. No allocation.
  void push(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::Ref<Eigen::VectorXd> out);
  // True when the last 2m - 1 inputs were identical, i.e. the output equals the input.
  bool settled() const { return identical_run_ >= 2 * taps_ - 1; }

 private:
  void push_stage(std::vector<Eigen::VectorXd>& ring, Eigen::VectorXd& sum, int& pushes,
                  const Eigen::Ref<const Eigen::VectorXd>& value, Eigen::Ref<Eigen::VectorXd> mean);

  int taps_;
  int head_ = 0;  // slot of the oldest sample in both rings
  std::vector<Eigen::VectorXd> first_ring_, second_ring_;
  Eigen::VectorXd first_sum_, second_sum_, first_out_, last_input_;
  int first_pushes_ = 0, second_pushes_ = 0;
  int identical_run_;
};

// Per-axis jerk bound of the filtered trajectory: 2 A_max^j / (m T).
Eigen::VectorXd s_filter_jerk_bound(const Eigen::VectorXd& max_acceleration, int taps,
                                    double period);
// The smallest m whose jerk bound is within `max_jerk` on every axis; std::invalid_argument when a
// jerk limit is not a finite number > 0, or when m would be above kMaxSFilterTaps (saying how
// many it would be).
int s_filter_taps_for_jerk(const Eigen::VectorXd& max_acceleration, const Eigen::VectorXd& max_jerk,
                           double period);
// Per-axis bound of |filtered - input delayed by m - 1 samples|: A_max^j T^2 (m^2 - 1) / 12.
Eigen::VectorXd s_filter_deviation_bound(const Eigen::VectorXd& max_acceleration, int taps,
                                         double period);

}  // namespace mrtsltp::planner
