// SIGINT and SIGTERM during `mrtsltp run` (docs/run-output.md, "Interrupted runs"; docs/scale.md,
// "Interrupted suites"): no temporary file is left, a run's record is whole or absent, and a
// suite passes the signal on to its workers, writes its files for what ran, then ends by it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <optional>

#include "child_process.hpp"
#include "cli_run.hpp"
#include "suite_files.hpp"

namespace mrtsltp::app::testing {
namespace {

namespace fs = std::filesystem;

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

// Sends `signal` and waits for the end: the wait status (0 when it could not be waited for).
int end_by_signal(ChildProcess& child, int signal) {
  EXPECT_TRUE(child.send(signal));
  const std::optional<ChildProcess::End> end = child.wait();
  EXPECT_TRUE(end.has_value());
  return end ? end->status : 0;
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
      ChildProcess child({"run", dir + "/arc.yaml", "-o", out});
      ASSERT_TRUE(child.started());
      const std::string trigger = in_report ? out + "/summary.json" : out;
      ASSERT_TRUE(wait_until([&] { return fs::exists(trigger); })) << trigger;
      const int status = end_by_signal(child, signal);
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
  ChildProcess child({"run", in, "-o", out, "-j", "1"});
  ASSERT_TRUE(child.started());
  ASSERT_TRUE(wait_until([&] { return fs::exists(out + "/a/summary.json"); }));
  const int status = end_by_signal(child, SIGTERM);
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
