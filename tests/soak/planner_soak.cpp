// The soak: many more random command cases (command_case.hpp) than the property test runs, each
// with both blends, through the independent checker. Not a ctest test (its length is chosen by the
// caller): run by scripts/soak.sh, which sets
//   MRTSLTP_SOAK_FIRST_SEED  the first seed (default 1000000: beyond the property test's 1..800)
//   MRTSLTP_SOAK_CASES       how many consecutive seeds (default 1000)
// A failure names its seed: `MRTSLTP_SOAK_FIRST_SEED=S MRTSLTP_SOAK_CASES=1` replays it.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "command_case.hpp"

namespace mrtsltp::planner {
namespace {

std::uint64_t environment_count(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (*end != '\0' || text[0] == '-') {
    ADD_FAILURE() << name << ": not a whole number: " << text;
    return 0;
  }
  return value;
}

TEST(PlannerSoak, RandomCommandSequencesKeepEveryInvariant) {
  const std::uint64_t first = environment_count("MRTSLTP_SOAK_FIRST_SEED", 1'000'000);
  const std::uint64_t cases = environment_count("MRTSLTP_SOAK_CASES", 1000);
  const std::uint64_t step = cases >= 10 ? cases / 10 : 1;
  for (std::uint64_t i = 0; i < cases; ++i) {
    const std::uint64_t seed = first + i;
    for (const Blend blend : testing::kBlends) {
      const std::string failure = testing::first_failure(testing::random_command_case(seed, blend));
      ASSERT_EQ(failure, "") << "seed " << seed << ", blend " << blend_name(blend);
    }
    if ((i + 1) % step == 0) std::cerr << "soak: " << i + 1 << "/" << cases << " cases\n";
  }
}

}  // namespace
}  // namespace mrtsltp::planner
