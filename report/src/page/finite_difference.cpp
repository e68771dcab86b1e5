#include "finite_difference.hpp"

namespace mrtsltp::report::detail {

Sampled first_difference(const std::vector<double>& t, const std::vector<double>& y) {
  Sampled d;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) {
    d.t.push_back(0.5 * (t[i] + t[i + 1]));
    d.y.push_back((y[i + 1] - y[i]) / (t[i + 1] - t[i]));
  }
  return d;
}

Sampled second_difference(const std::vector<double>& t, const std::vector<double>& y) {
  const Sampled slope = first_difference(t, y);
  Sampled d;
  for (std::size_t i = 0; i + 1 < slope.y.size(); ++i) {
    d.t.push_back(t[i + 1]);
    d.y.push_back((slope.y[i + 1] - slope.y[i]) / (slope.t[i + 1] - slope.t[i]));
  }
  return d;
}

}  // namespace mrtsltp::report::detail
