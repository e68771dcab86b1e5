// `plan` streams (docs/cli.md): its memory does not grow with the input. A million segments are
// planned within 20 MiB of the process's own start-up peak, both measured from outside (the
// child's peak resident set, getrusage of the waited-for process).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "cli_run.hpp"

namespace mrtsltp::app::testing {
namespace {

// Runs the executable with `arguments` (stdout and stderr to /dev/null); returns its exit status
// and its peak resident set in KiB.
std::pair<int, long> run_measured(const std::vector<std::string>& arguments) {
  ChildProcess child(arguments);
  const std::optional<ChildProcess::End> end = child.wait();
  if (!end) return {-1, 0};
  return {WIFEXITED(end->status) ? WEXITSTATUS(end->status) : -1, end->peak_resident_kib};
}

TEST(PlanMemory, AMillionSegmentsWithinTwentyMebibytesOfStartUp) {
  const std::string dir = temporary_directory("memory");
  {
    std::ofstream csv(dir + "/big.csv");
    csv << "q1,q2,q3,q4,q5,q6\n";
    char row[160];
    for (int i = 0; i <= 1'000'000; ++i) {  // a zig-zag: every point a corner
      const double s = i * 1e-3, z = (i % 2) * 1e-5;
      std::snprintf(row, sizeof row, "%.6f,%.5f,%.6f,%.5f,%.6f,%.5f\n", s, z, 0.5 * s, z, -s, z);
      csv << row;
    }
  }
  write_file(dir + "/small.csv", "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n1,0,0,0,0,0\n1,1,0,0,0,0\n");
  const std::vector<std::string> limits{"--vmax",        "4",        "--amax", "30",
                                        "--max-samples", "100000000"};
  auto with = [&](std::vector<std::string> a) {
    a.insert(a.end(), limits.begin(), limits.end());
    return a;
  };
  const auto small = run_measured(with({"plan", dir + "/small.csv", "-o", "/dev/null"}));
  ASSERT_EQ(small.first, 0);
  const auto big = run_measured(with({"plan", dir + "/big.csv", "-o", "/dev/null"}));
  ASSERT_EQ(big.first, 0);
  std::printf("  peak resident set: 3 points %ld KiB, 1 000 000 segments %ld KiB (+%ld KiB)\n",
              small.second, big.second, big.second - small.second);
  EXPECT_LE(big.second - small.second, 20 * 1024);
  std::remove((dir + "/big.csv").c_str());
}

}  // namespace
}  // namespace mrtsltp::app::testing
