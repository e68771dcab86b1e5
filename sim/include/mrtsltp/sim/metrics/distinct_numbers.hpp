// Two figures printed side by side in a message ("0.0201 > 0.02"): as short as the usual six
// significant digits allow, longer only where six would print two different values alike.
#pragma once

#include <string>
#include <utility>

namespace mrtsltp::sim {

// `a` and `b` as text, each with the fewest significant digits from 6 up to 17 at which the two
// texts differ whenever a != b (17 digits round-trip a double, so they always differ by then).
// When a == b, or either is not finite, both have 6 digits. A limit exceeded by 1e-9 relative
// reads "1.000000001 > 1", not "1 > 1".
std::pair<std::string, std::string> distinct_numbers(double a, double b);

}  // namespace mrtsltp::sim
