#include "plot_axes.hpp"

#include <algorithm>
#include <cmath>

namespace mrtsltp::report::detail {

namespace {

constexpr int kMaxGridLines = 20;

double round_step(double raw) {
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0}) {
    if (m * base >= raw * (1 - 1e-9)) {
      return m * base;
    }
  }
  return 10.0 * base;
}

// Widens [min, max]: by `pad` of the span on each side, or around a constant value.
void widen(double& min, double& max, double pad) {
  if (max - min <= 1e-12 * std::max(1.0, std::abs(max))) {
    // A constant signal: show it centred in a band of +-10% of its value (or +-1 around zero).
    const double half = min == 0.0 ? 1.0 : 0.1 * std::abs(min);
    min -= half;
    max += half;
  } else {
    const double margin = pad * (max - min);
    min -= margin;
    max += margin;
  }
}

}  // namespace

AxisTicks nice_axis(double min, double max, int target, double pad) {
  widen(min, max, pad);
  const AxisTicks coarse =
      axis_with_step(min, max, round_step((max - min) / std::max(1, target)), 0.0);
  // Rounding both ends out to the step can leave a band of data in a range twice as wide (-1.3
  // to 1.3 on -2 to 2). The next finer round step is taken when it saves a fifth of the range
  // and needs at most half as many intervals again as asked for.
  const AxisTicks fine = axis_with_step(min, max, finer_step(coarse.step), 0.0);
  const bool tighter = (fine.hi - fine.lo) <= 0.8 * (coarse.hi - coarse.lo);
  return tighter && 2 * (fine.count - 1) <= 3 * std::max(1, target) ? fine : coarse;
}

double finer_step(double step) {
  // Round steps are at most 2.5 apart, so the round step just above step / 2.5 is the next one.
  return round_step(step / 2.5 * 1.001);
}

AxisTicks axis_with_step(double min, double max, double step, double pad) {
  widen(min, max, pad);
  AxisTicks axis;
  for (;;) {
    axis.lo = std::floor(min / step + 1e-9) * step;
    axis.hi = std::ceil(max / step - 1e-9) * step;
    axis.count = static_cast<int>(std::lround((axis.hi - axis.lo) / step)) + 1;
    if (axis.count <= kMaxGridLines) {
      break;
    }
    step = round_step(step * 1.01);  // the next round step up
  }
  axis.step = step;
  // Enough decimals to tell neighbouring ticks apart; mjr_figure strips trailing zeros.
  int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(step / std::pow(10.0, -decimals) - std::round(step / std::pow(10.0, -decimals))) >
      1e-6) {
    ++decimals;  // 2.5 x 10^k needs one more digit than its power of ten
  }
  axis.format = "%." + std::to_string(std::min(decimals, 9)) + "f";
  return axis;
}

}  // namespace mrtsltp::report::detail
