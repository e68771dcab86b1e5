#include "mrtsltp/sim/metrics/distinct_numbers.hpp"

#include <cmath>
#include <cstdio>

namespace mrtsltp::sim {

namespace {

// Six significant digits is what std::ostream prints by default, so the usual message is as
// before; seventeen is enough for any two different doubles to print differently.
constexpr int kUsualDigits = 6;
constexpr int kRoundTripDigits = 17;

std::string with_digits(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

}  // namespace

std::pair<std::string, std::string> distinct_numbers(double a, double b) {
  int digits = kUsualDigits;
  if (a != b && std::isfinite(a) && std::isfinite(b)) {
    while (digits < kRoundTripDigits && with_digits(a, digits) == with_digits(b, digits)) ++digits;
  }
  return {with_digits(a, digits), with_digits(b, digits)};
}

}  // namespace mrtsltp::sim
