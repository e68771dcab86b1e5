// Every numeric option of `plan` has a documented range (docs/cli.md) and is refused outside it
// with exit 2 and one line naming the option; the bounds themselves are accepted, so each bound
// is a threshold with a test on both sides of it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_run.hpp"

namespace mrtsltp::app::testing {
namespace {

struct OptionRange {
  const char* option;                 // as typed, e.g. "--lookahead"
  std::vector<const char*> accepted;  // the bounds and values just inside them
  std::vector<const char*> refused;   // outside, NaN, inf, negative, huge, malformed
};

// Values no option accepts.
const std::vector<const char*> kNeverValid = {"nan", "NaN", "inf", "-inf", "1e400", "-1e400",
                                              "x",   "",    "1,",  "0x10", "1 2"};

const OptionRange kRanges[] = {
    {"--lookahead", {"1", "1048576", "2", "auto"}, {"0", "-1", "1048577", "1e20", "2.5", "-0"}},
    {"--period", {"1e-6", "1", "0.002"}, {"0", "-0.001", "9.99e-7", "1.0000001", "1e300", "-0"}},
    {"--filter-taps", {"0", "10000", "3"}, {"-1", "10001", "2147483647", "1e10", "0.5"}},
    {"--corner-tolerance", {"1e-3", "1e300"}, {"0", "-1", "-0"}},
    {"--max-samples", {"10000000000", "1e6"}, {"1", "0", "-1", "10000000001", "1e30", "2.5"}},
    {"--stop-at", {"0", "1e300"}, {"-1", "-1e-300"}},
    {"--resume-at", {}, {"-1", "-1e-300"}},  // accepted values: after a stop, below
};

std::string plan_arguments(const std::string& dir, const std::string& extra) {
  return "plan " + dir + "/in.csv -o " + dir + "/out.csv --vmax 1 --amax 10 " + extra;
}

class OptionRanges : public ::testing::TestWithParam<OptionRange> {};

TEST_P(OptionRanges, OutsideTheRangeExitsTwoNamingTheOptionInsideItPlans) {
  const OptionRange& range = GetParam();
  const std::string dir = temporary_directory(std::string("range") + (range.option + 2));
  write_file(dir + "/in.csv", "q1,q2\n0,0\n0.01,0.02\n");
  std::vector<const char*> refused = range.refused;
  refused.insert(refused.end(), kNeverValid.begin(), kNeverValid.end());
  for (const char* value : refused) {
    const auto r = run_cli(plan_arguments(dir, std::string(range.option) + " '" + value + "'"));
    EXPECT_EQ(r.status, 2) << range.option << " " << value << ": " << r.err;
    EXPECT_EQ(r.err.rfind(std::string("mrtsltp: error: ") + range.option + ": ", 0), 0u)
        << range.option << " " << value << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(file_exists(dir + "/out.csv"));
  }
  for (const char* value : range.accepted) {
    const auto r = run_cli(plan_arguments(dir, std::string(range.option) + " " + value));
    EXPECT_EQ(r.status, 0) << range.option << " " << value << ": " << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, OptionRanges, ::testing::ValuesIn(kRanges), [](const auto& info) {
  std::string name;
  for (const char* c = info.param.option + 2; *c; ++c)
    if (*c != '-') name += *c;
  return name;
});

TEST(OptionRanges, ResumeAfterAStopAcceptsItsRange) {
  const std::string dir = temporary_directory("range-resume");
  write_file(dir + "/in.csv", "q1\n0\n0.01\n");
  EXPECT_EQ(run_cli(plan_arguments(dir, "--stop-at 0 --resume-at 0")).status, 0);
  EXPECT_EQ(run_cli(plan_arguments(dir, "--stop-at 0 --resume-at 0.5")).status, 0);
}

TEST(OptionRanges, TheOverrideTimeAndFactorHaveTheirRanges) {
  const std::string dir = temporary_directory("range-override");
  write_file(dir + "/in.csv", "q1\n0\n0.01\n");
  for (const char* ok : {"0:0.001", "0:100", "1e300:1"})
    EXPECT_EQ(run_cli(plan_arguments(dir, std::string("--override ") + ok)).status, 0) << ok;
  for (const char* bad : {"0:0.000999", "0:100.001", "-1:1", "nan:1", "0:nan", "inf:1", "0:inf",
                          "0:-1", "1e400:1", "0:1e400", ":1", "0:"}) {
    const auto r = run_cli(plan_arguments(dir, std::string("--override '") + bad + "'"));
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err.rfind("mrtsltp: error: --override: ", 0), 0u) << bad << ": " << r.err;
  }
}

TEST(OptionRanges, AJerkLimitThatNeedsTooManyFilterTapsIsRefused) {
  const std::string dir = temporary_directory("range-jerk");
  write_file(dir + "/in.csv", "q1\n0\n0.01\n");
  // m = ceil(2 A / (J T)) = ceil(2 * 10 / (J * 0.001)): 10000 taps at J = 2, 10001 just below.
  const auto r = run_cli(plan_arguments(dir, "--max-jerk 2 --json"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"filter_taps\":10000"), std::string::npos) << r.out;
  for (const char* bad : {"1.9999", "1e-300", "0", "-1", "nan", "inf"}) {
    const auto r = run_cli(plan_arguments(dir, std::string("--max-jerk ") + bad));
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err.rfind("mrtsltp: error: --max-jerk: ", 0), 0u) << bad << ": " << r.err;
  }
  // Too many taps is said with the one bound, however many are needed (1e-4 needed more than 1e6,
  // and was reported against that instead).
  for (const auto& [bad, needed] : {std::pair<const char*, const char*>{"1.9999", "10001"},
                                    {"1e-4", "200000000"},
                                    {"1e-300", "2e+304"}}) {
    const auto r = run_cli(plan_arguments(dir, std::string("--max-jerk ") + bad));
    EXPECT_NE(r.err.find(std::string("needs ") + needed +
                         " S-filter taps (m = ceil(2 A_max / (J T))), more than 10000"),
              std::string::npos)
        << bad << ": " << r.err;
  }
}

TEST(OptionRanges, TheLimitsMustBeFiniteAndPositive) {
  const std::string dir = temporary_directory("range-limits");
  write_file(dir + "/in.csv", "q1\n0\n0.01\n");
  for (const char* option : {"--vmax", "--amax"}) {
    for (const char* bad : {"0", "-1", "nan", "inf", "1e400", "x", "1,,2"}) {
      const std::string other = std::string(option) == "--vmax" ? "--amax 10" : "--vmax 1";
      const auto r = run_cli("plan " + dir + "/in.csv -o " + dir + "/out.csv " + other + " " +
                             option + " '" + bad + "'");
      EXPECT_EQ(r.status, 2) << option << " " << bad;
      EXPECT_EQ(r.err.rfind(std::string("mrtsltp: error: ") + option + ": ", 0), 0u)
          << option << " " << bad << ": " << r.err;
    }
  }
}

}  // namespace
}  // namespace mrtsltp::app::testing
