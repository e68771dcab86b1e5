// Velocities and accelerations of sampled positions, for the plots. The first difference of two
// consecutive samples is the exact mean slope between them, so it is placed at their midpoint;
// the planner's velocity limit is checked on exactly these values (docs/architecture.md, "The
// planner's invariants"), and a plot of them shows what the check saw. Sample spacing may vary
// (input.csv's times).
#pragma once

#include <vector>

namespace mrtsltp::report::detail {

struct Sampled {
  std::vector<double> t;
  std::vector<double> y;
};

// (y[i+1] - y[i]) / (t[i+1] - t[i]) at (t[i] + t[i+1]) / 2: n - 1 values. t strictly increasing.
Sampled first_difference(const std::vector<double>& t, const std::vector<double>& y);

// The change of the two neighbouring slopes over the distance of their midpoints, at t[i] for
// each interior sample: n - 2 values (the usual second difference at uniform spacing).
Sampled second_difference(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace mrtsltp::report::detail
