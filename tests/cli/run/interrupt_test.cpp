// SIGINT and SIGTERM during `mrtsltp run` (docs/run-output.md, "Interrupted runs"; docs/scale.md,
// "Interrupted suites"): no temporary file is left, a run's record is whole or absent, and a
// suite passes the signal on to its workers, writes its files for what ran, then ends by it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "cli_run.hpp"
#include "suite_files.hpp"

namespace mrtsltp::app::testing {
namespace {

namespace fs = std::filesystem;

// `mrtsltp ARGS...` as a shell would start it: the signals at their default, output discarded.
pid_t spawn(const std::vector<std::string>& arguments) {
  std::vector<std::string> words{cli_path()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int error =
      posix_spawn(&pid, words[0].c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return error == 0 ? pid : -1;
}

bool wait_until(const std::function<bool()>& condition) {
  for (int i = 0; i < 12000; ++i) {  // a minute: the machine may be loaded
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::vector<std::string> temporaries_in(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos)
      found.push_back(e.path().string());
  }
  return found;
}

const std::vector<std::string> kRecord = {"summary.json", "trajectory.csv", "input.csv",
                                          "drives.csv", "junit.xml"};

// How many of the record's files the run folder holds.
std::size_t record_files(const std::string& dir) {
  std::size_t n = 0;
  for (const std::string& f : kRecord) n += fs::exists(dir + "/" + f);
  return n;
}

int end_by_signal(pid_t pid, int signal) {
  EXPECT_EQ(::kill(pid, signal), 0);
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
  return status;
}

// Interrupted during the simulation (as soon as its folder is there) and during the report (once
// summary.json, the record's last file, is written): ended by the signal, no temporary file, and
// the record all there or not at all; caught while writing the report, it is all there.
TEST(RunInterrupted, LeavesNoTemporaryFileAndTheWholeRecordOrNone) {
  const std::string dir = temporary_directory("run-interrupted");
  write_file(dir + "/arc.yaml", arc_scenario("arc"));
  for (const int signal : {SIGINT, SIGTERM}) {
    for (const bool in_report : {false, true}) {
      const std::string out = dir + "/out-" + std::to_string(signal) + (in_report ? "-r" : "-s");
      const pid_t pid = spawn({"run", dir + "/arc.yaml", "-o", out});
      ASSERT_GT(pid, 0);
      const std::string trigger = in_report ? out + "/summary.json" : out;
      ASSERT_TRUE(wait_until([&] { return fs::exists(trigger); })) << trigger;
      const int status = end_by_signal(pid, signal);
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal)
          << "status " << status << (in_report ? " in the report" : " in the simulation");
      EXPECT_EQ(temporaries_in(out), std::vector<std::string>());
      const std::size_t n = record_files(out);
      EXPECT_TRUE(n == 0 || n == kRecord.size()) << n << " of the record's files";
      if (in_report) {
        EXPECT_EQ(n, kRecord.size());
        EXPECT_EQ(read_json(out + "/summary.json").at("scenario"), "arc");
      }
    }
  }
}

// A suite's parent stopped while its first worker renders (-j 1): the worker gets the signal too,
// the others never start, and runs.json, junit.xml and the page list all three before the parent
// ends by the signal; nothing is left half-written.
TEST(RunInterrupted, ASuitePassesTheSignalOnAndWritesItsFilesForWhatRan) {
  const std::string dir = temporary_directory("suite-interrupted");
  const std::string in = scenario_folder(dir, "in", {{"a", ""}, {"b", ""}, {"c", ""}});
  const std::string out = dir + "/out";
  const pid_t pid = spawn({"run", in, "-o", out, "-j", "1"});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_until([&] { return fs::exists(out + "/a/summary.json"); }));
  const int status = end_by_signal(pid, SIGTERM);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  EXPECT_EQ(temporaries_in(out), std::vector<std::string>());
  const nlohmann::json runs = read_json(out + "/runs.json");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].at("scenario"), "a");
  EXPECT_EQ(runs[0].at("end"), "finished");  // its record was complete when the signal came
  for (int i : {1, 2}) {
    EXPECT_EQ(runs[i].at("end"), "error");
    EXPECT_EQ(runs[i].at("error"), "not run: the suite was interrupted by signal 15 (Terminated)");
  }
  EXPECT_TRUE(file_exists(out + "/junit.xml"));
  EXPECT_TRUE(file_exists(out + "/index.html"));
  EXPECT_EQ(record_files(out + "/a"), kRecord.size());
  EXPECT_FALSE(file_exists(out + "/b/trajectory.csv"));
}

}  // namespace
}  // namespace mrtsltp::app::testing
