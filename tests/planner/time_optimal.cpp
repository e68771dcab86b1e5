#include "time_optimal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrtsltp::planner::testing {

namespace {

// The path resampled at equal arc length, with first and second derivatives by s.
struct Grid {
  double ds = 0;
  std::vector<Eigen::VectorXd> dq, ddq;
};

Grid resample(const std::vector<Eigen::VectorXd>& path, double step) {
  std::vector<Eigen::VectorXd> p;
  std::vector<double> s;
  for (const auto& q : path) {
    if (!p.empty() && (q - p.back()).norm() == 0) continue;
    s.push_back(p.empty() ? 0.0 : s.back() + (q - p.back()).norm());
    p.push_back(q);
  }
  const double length = s.back();
  // Not finer than the path's own points: the path between them is a chord, whose corners a
  // finer grid would read as infinite curvature.
  step = std::max(step, length / static_cast<double>(p.size()));
  const int n = std::max(8, static_cast<int>(std::ceil(length / step)));
  std::vector<Eigen::VectorXd> q(static_cast<std::size_t>(n) + 1);
  std::size_t k = 0;
  for (int i = 0; i <= n; ++i) {
    const double si = length * i / n;
    while (k + 2 < s.size() && s[k + 1] < si) ++k;
    const double f = s[k + 1] > s[k] ? std::clamp((si - s[k]) / (s[k + 1] - s[k]), 0.0, 1.0) : 0.0;
    q[static_cast<std::size_t>(i)] = p[k] + f * (p[k + 1] - p[k]);
  }
  Grid g;
  g.ds = length / n;
  for (int i = 0; i <= n; ++i) {
    const int a = std::max(0, i - 1), b = std::min(n, i + 1);
    g.dq.push_back((q[b] - q[a]) / ((b - a) * g.ds));
    const int c = std::clamp(i, 1, n - 1);
    g.ddq.push_back((q[c + 1] - 2 * q[c] + q[c - 1]) / (g.ds * g.ds));
  }
  return g;
}

// The interval of s-ddot allowed at grid point i for s-dot^2 = x (empty: lo > hi).
void acceleration_range(const Grid& g, std::size_t i, double x, const Eigen::VectorXd& amax,
                        double& lo, double& hi) {
  lo = -std::numeric_limits<double>::infinity();
  hi = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < amax.size(); ++j) {
    const double a = g.dq[i][j], b = g.ddq[i][j] * x;
    if (std::abs(a) < 1e-12) {
      if (std::abs(b) > amax[j]) lo = 1, hi = 0;
      continue;
    }
    const double u1 = (-amax[j] - b) / a, u2 = (amax[j] - b) / a;
    lo = std::max(lo, std::min(u1, u2));
    hi = std::min(hi, std::max(u1, u2));
  }
}

double velocity_cap(const Grid& g, std::size_t i, const Eigen::VectorXd& vmax) {
  double cap = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < vmax.size(); ++j) {
    const double a = std::abs(g.dq[i][j]);
    if (a > 0) cap = std::min(cap, (vmax[j] / a) * (vmax[j] / a));
  }
  return cap;
}

}  // namespace

double time_optimal_duration(const std::vector<Eigen::VectorXd>& path, const Eigen::VectorXd& vmax,
                             const Eigen::VectorXd& amax, double grid_step) {
  const Grid g = resample(path, grid_step);
  const std::size_t n = g.dq.size();
  // Backward: the largest x_i from which x_{i+1} in [0, upper[i+1]] is reachable (x' = 2 u ds).
  std::vector<double> upper(n, 0.0);
  for (std::size_t i = n - 1; i-- > 0;) {
    double lo = 0, hi = velocity_cap(g, i, vmax);
    auto feasible = [&](double x) {
      double ulo, uhi;
      acceleration_range(g, i, x, amax, ulo, uhi);
      ulo = std::max(ulo, -x / (2 * g.ds));
      uhi = std::min(uhi, (upper[i + 1] - x) / (2 * g.ds));
      return ulo <= uhi;
    };
    if (!std::isfinite(hi)) hi = 1e6;
    if (feasible(hi)) {
      upper[i] = hi;
      continue;
    }
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (feasible(mid) ? lo : hi) = mid;
    }
    upper[i] = lo;
  }
  // Forward: from rest, the largest acceleration that stays within the controllable set.
  double x = 0, time = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    double ulo, uhi;
    acceleration_range(g, i, x, amax, ulo, uhi);
    uhi = std::min(uhi, (upper[i + 1] - x) / (2 * g.ds));
    const double next = std::max(0.0, x + 2 * std::max(uhi, ulo) * g.ds);
    time += 2 * g.ds / (std::sqrt(x) + std::sqrt(next) + 1e-300);
    x = next;
  }
  return time;
}

}  // namespace mrtsltp::planner::testing
