// Where `plan` reads and writes (docs/cli.md): standard input and output, targets that are not
// regular files (written directly, never replaced), an output that is the input (refused,
// whatever its name), and a plan ended by a signal (no temporary file left behind).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "child_process.hpp"
#include "cli_run.hpp"

namespace mrtsltp::app::testing {
namespace {

class PlanOutputCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temporary_directory(::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_file(in(), "q1,q2\n0,0\n1,0\n1,1\n");
  }
  std::string in() const { return dir_ + "/in.csv"; }
  // Files in the test's directory other than in.csv.
  std::vector<std::string> others() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      if (e.path().filename() != "in.csv") names.push_back(e.path().filename().string());
    return names;
  }
  std::string dir_;
  const std::string limits_ = " --vmax 2 --amax 20";
};

TEST_F(PlanOutputCli, StandardInputAndOutputMakeAPipe) {
  const CliResult file = run_cli("plan " + in() + " -o " + dir_ + "/out.csv" + limits_);
  ASSERT_EQ(file.status, 0) << file.err;
  const CliResult piped = run_cli("plan - -o -" + limits_, in());
  ASSERT_EQ(piped.status, 0) << piped.err;
  EXPECT_EQ(piped.out, read_file(dir_ + "/out.csv"));
  EXPECT_GT(piped.out.size(), 1000u);
}

TEST_F(PlanOutputCli, ErrorsOnStandardInputKeepTheirLine) {
  write_file(in(), "q1,q2\n0,0\n1,x\n");
  const CliResult r = run_cli("plan - -o -" + limits_, in());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("stdin:3:3: q2:"), std::string::npos) << r.err;
}

TEST_F(PlanOutputCli, TheJsonSummaryCannotShareStandardOutput) {
  const CliResult r = run_cli("plan " + in() + " -o - --json" + limits_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--json:"), std::string::npos) << r.err;
}

TEST_F(PlanOutputCli, AnOutputThatIsTheInputIsRefusedWhateverItsName) {
  ASSERT_EQ(::link(in().c_str(), (dir_ + "/hard.csv").c_str()), 0);
  ASSERT_EQ(::symlink(in().c_str(), (dir_ + "/soft.csv").c_str()), 0);
  const std::string before = read_file(in());
  for (const std::string& target :
       {in(), dir_ + "/hard.csv", dir_ + "/soft.csv",
        dir_ + "/../" + std::filesystem::path(dir_).filename().string() + "/in.csv"}) {
    const CliResult r = run_cli("plan " + in() + " -o " + target + limits_);
    EXPECT_EQ(r.status, 2) << target;
    EXPECT_NE(r.err.find("is the input file"), std::string::npos) << r.err;
  }
  const CliResult r = run_cli("plan - -o " + in() + limits_, in());  // stdin redirected from it
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(read_file(in()), before);
}

TEST_F(PlanOutputCli, ADeviceIsWrittenDirectlyNotReplaced) {
  struct stat before;
  ASSERT_EQ(::stat("/dev/null", &before), 0);
  const CliResult r = run_cli("plan " + in() + " -o /dev/null" + limits_);
  ASSERT_EQ(r.status, 0) << r.err;
  struct stat after;
  ASSERT_EQ(::lstat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(after.st_ino, before.st_ino);
  // /dev/stdout, here the file run_cli captures: the data arrives there, the link stays.
  const CliResult to_stdout = run_cli("plan " + in() + " -o /dev/stdout" + limits_);
  ASSERT_EQ(to_stdout.status, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out.rfind("t,q1,q2\n0,0,0\n", 0), 0u) << to_stdout.out.substr(0, 40);
  struct stat link;
  ASSERT_EQ(::lstat("/dev/stdout", &link), 0);
  EXPECT_TRUE(S_ISLNK(link.st_mode));
}

TEST_F(PlanOutputCli, AFifoIsWrittenDirectly) {
  const std::string fifo = dir_ + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream pipe(fifo, std::ios::binary);
    received.assign(std::istreambuf_iterator<char>(pipe), {});
  });
  const CliResult r = run_cli("plan " + in() + " -o " + fifo + limits_);
  reader.join();
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(received.rfind("t,q1,q2\n0,0,0\n", 0), 0u);
  struct stat after;
  ASSERT_EQ(::lstat(fifo.c_str(), &after), 0);
  EXPECT_TRUE(S_ISFIFO(after.st_mode));
}

// A plan long enough to be caught while writing: the signal must leave neither the output nor
// its temporary file, and end the process by that signal.
void expect_signal_removes_the_temporary(const std::string& dir, int signal) {
  std::string csv = "q1,q2\n";
  for (int i = 0; i < 200000; ++i)
    csv += std::to_string(i * 1e-3) + "," + std::to_string((i % 2) * 1e-3) + "\n";
  write_file(dir + "/big.csv", csv);
  ChildProcess child(
      {"plan", dir + "/big.csv", "-o", dir + "/out.csv", "--vmax", "0.05", "--amax", "20"});
  ASSERT_TRUE(child.started());
  // Wait until the temporary file has data in it: the plan is being written.
  const bool writing = wait_until([&] {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      std::error_code gone;  // renamed or removed since it was listed
      const std::string name = e.path().filename().string();
      const auto size = std::filesystem::file_size(e.path(), gone);
      if (name.rfind("out.csv.tmp.", 0) == 0 && !gone && size > 0) return true;
    }
    return false;
  });
  ASSERT_TRUE(writing) << "the plan never started writing";
  ASSERT_TRUE(child.send(signal));
  const std::optional<ChildProcess::End> end = child.wait();
  ASSERT_TRUE(end.has_value());
  const int status = end->status;
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << "status " << status;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind("out.csv", 0), std::string::npos)
        << e.path() << " left behind";
}

TEST_F(PlanOutputCli, SigtermLeavesNoTemporaryFile) {
  expect_signal_removes_the_temporary(dir_, SIGTERM);
}

TEST_F(PlanOutputCli, SigintLeavesNoTemporaryFile) {
  expect_signal_removes_the_temporary(dir_, SIGINT);
}

}  // namespace
}  // namespace mrtsltp::app::testing

namespace mrtsltp::app::testing {
namespace {

// Limits for which the plan cannot be represented: refused, naming the option or the line.
TEST(PlanRepresentabilityCli, LimitsTooSmallToPlanAreRefused) {
  const std::string dir = temporary_directory("representable");
  write_file(dir + "/in.csv", "q1,q2\n0,0\n1,0\n1,1\n");
  const std::string plan = "plan " + dir + "/in.csv -o " + dir + "/out.csv --amax 20 ";
  CliResult r = run_cli(plan + "--vmax 1e-300");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--vmax: '1e-300' is below the lowest speed the planner can represent"),
            std::string::npos)
      << r.err;
  r = run_cli(plan + "--vmax 1,1e-160");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--vmax: '1e-160'"), std::string::npos) << r.err;
  // Representable, but the first segment would take 1e153 s: more than 2^53 periods.
  r = run_cli(plan + "--vmax 1e-150");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("in.csv:3: the segment would take up to"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/out.csv"));
  r = run_cli(plan + "--vmax 1e-3 --max-samples 100");  // representable, only too long
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--max-samples"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mrtsltp::app::testing
