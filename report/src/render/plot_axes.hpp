// Axis ranges with round tick steps. mjvFigure spaces its grid lines evenly over the axis range,
// so a range that is a whole number of round steps gives tick labels like 0, 0.5, 1.
#pragma once

#include <string>

namespace mrtsltp::report::detail {

struct AxisTicks {
  double lo = 0.0;
  double hi = 1.0;
  double step = 1.0;
  int count = 2;       // grid lines including both ends (mjr_figure draws at most 20)
  std::string format;  // printf format for one tick value, e.g. "%.2f"
};

// The smallest range [lo, hi] that contains [min, max], starts and ends on a multiple of a round
// step (1, 2, 2.5 or 5 times a power of ten) and has about `target` intervals. `pad` widens the
// data range by that fraction on each side first, so curves do not run along the frame.
AxisTicks nice_axis(double min, double max, int target, double pad);

// The next round step below `step` (a round step itself): 1 -> 0.5, 2.5 -> 2, 5 -> 2.5.
double finer_step(double step);

// The same with a given round step (from nice_axis on another axis), for plots whose two axes
// share a scale; the step grows if the range would need more than 20 grid lines.
AxisTicks axis_with_step(double min, double max, double step, double pad);

}  // namespace mrtsltp::report::detail
