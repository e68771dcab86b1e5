// `mrtsltp report RUN_DIR` as a user runs it: exit 0 and the report written; exit 2 and one line
// on stderr naming the file when a run file is missing or malformed. Skipped when the executable
// has not been built (report_tests does not depend on it).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "report_test_support.hpp"
#include "synthetic_run.hpp"

namespace mrtsltp::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs `mrtsltp report DIR` with stdout and stderr captured to files in `scratch`.
Result report_command(const std::string& dir, const test::ScratchDir& scratch) {
  const std::string out = scratch.file("stdout.txt");
  const std::string err = scratch.file("stderr.txt");
  const std::string command =
      std::string("'") + MRTSLTP_CLI_PATH + "' report '" + dir + "' >'" + out + "' 2>'" + err + "'";
  const int raw = std::system(command.c_str());
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

class ReportCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(MRTSLTP_CLI_PATH)) {
      GTEST_SKIP() << MRTSLTP_CLI_PATH << " is not built";
    }
    fs::create_directories(run_.path() / "run");
    test::write_synthetic_run((run_.path() / "run").string());
  }
  std::string run_dir() const { return (run_.path() / "run").string(); }

  test::ScratchDir run_;
};

TEST_F(ReportCommand, RendersTheReportAndExitsZero) {
  const Result r = report_command(run_dir(), run_);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, HasSubstr("index.html"));
  EXPECT_TRUE(fs::is_regular_file(run_dir() + "/index.html"));
  EXPECT_TRUE(fs::is_regular_file(run_dir() + "/frames/contact_sheet.png"));
}

TEST_F(ReportCommand, BadRunFilesExitTwoWithOneLineNamingTheFile) {
  fs::remove(run_dir() + "/trajectory.csv");
  Result r = report_command(run_dir(), run_);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, StartsWith("mrtsltp: error: " + run_dir() + "/trajectory.csv: "));
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;

  std::ofstream(run_dir() + "/trajectory.csv") << "t,cmd_q1\n0,x\n";
  r = report_command(run_dir(), run_);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("trajectory.csv:2:3: field 'cmd_q1': 'x' is not a number"));

  r = report_command(run_dir() + "/nowhere", run_);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("not a directory"));
  EXPECT_FALSE(fs::exists(run_dir() + "/index.html"));
}

}  // namespace
}  // namespace mrtsltp::report
