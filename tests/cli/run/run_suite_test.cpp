// `mrtsltp run` as a user runs it: output folders checked before simulating, names unique in a
// suite, a record for a run that stops with an error, worker processes giving the results of a
// serial run, one junit.xml for a suite, and shards (docs/cli.md, docs/scale.md).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "suite_files.hpp"

namespace mrtsltp::app::testing {
namespace {

using nlohmann::json;

// The wall-clock parts of a summary differ from run to run, whatever the physics did.
json without_wall_clock(json summary) {
  summary.erase("wall_s");
  summary.erase("realtime_factor");
  summary["planner"].erase("plan_us_median");
  summary["planner"].erase("plan_us_max");
  return summary;
}

TEST(RunOutput, AFileAsTheOutputFolderIsRefusedBeforeSimulating) {
  const std::string dir = temporary_directory("out-file");
  write_file(dir + "/a.yaml", arc_scenario("a"));
  write_file(dir + "/taken", "keep me");
  for (const std::string& input : {dir + "/a.yaml", dir}) {
    const CliResult r = run_cli("run " + input + " -o " + dir + "/taken --no-render");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("mrtsltp: error: --output: '" + dir + "/taken': is a file"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");  // nothing ran
    EXPECT_EQ(read_file(dir + "/taken"), "keep me");
  }
}

TEST(RunOutput, AnEmptyOrUncreatableOutputFolderIsRefused) {
  const std::string dir = temporary_directory("out-bad");
  write_file(dir + "/a.yaml", arc_scenario("a"));
  write_file(dir + "/file", "");
  CliResult r = run_cli("run " + dir + "/a.yaml -o '' --no-render");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mrtsltp: error: --output: the output folder's name is empty"),
            std::string::npos)
      << r.err;
  r = run_cli("run " + dir + "/a.yaml -o " + dir + "/file/sub --no-render");  // under a file
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--output: '" + dir + "/file/sub': cannot create the folder"),
            std::string::npos)
      << r.err;
  r = run_cli("run " + dir + "/a.yaml -o /proc/mrtsltp-no-such-place --no-render");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--output: '/proc/mrtsltp-no-such-place': cannot"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(RunOutput, ARunFolderThatIsAFileInASuiteIsRefused) {
  const std::string dir = temporary_directory("out-sub");
  const std::string in = scenario_folder(dir, "in", {{"a", ""}});
  std::filesystem::create_directories(dir + "/out");
  write_file(dir + "/out/a", "");
  const CliResult r = run_cli("run " + in + " -o " + dir + "/out --no-render");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--output: '" + dir + "/out': 'a' in it is a file"), std::string::npos)
      << r.err;
}

TEST(RunSuite, TwoScenariosOfOneNameAreRefusedNamingBothFiles) {
  const std::string dir = temporary_directory("dup");
  write_file(dir + "/first.yaml", arc_scenario("same"));
  write_file(dir + "/second.yaml", arc_scenario("same"));
  const CliResult r = run_cli("run " + dir + " -o " + dir + "/out --no-render");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mrtsltp: error: " + dir +
                       "/second.yaml: name: 'same' is also the name of " + dir + "/first.yaml"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(file_exists(dir + "/out"));
}

// A bus that loses every frame never reaches Op: the run has started (the drives are being
// brought up) and cannot go on. That is a result, not a crash: exit 1, and the whole record.
// What a bus that loses every frame says (docs/ethercat.md, "Start-up in a run").
constexpr const char* kNoOp =
    "the EtherCAT slaves did not reach Op within 500 cycles: slave 1 is in Safe-Op, AL status "
    "code 0x0000";

TEST(RunRecord, ARunThatStopsWithAnErrorWritesItsWholeRecord) {
  const std::string dir = temporary_directory("error-record");
  write_file(dir + "/lossy.yaml", arc_scenario("lossy", "bus:\n  loss_probability: 1\n"));
  const CliResult r = run_cli("run " + dir + "/lossy.yaml -o " + dir + "/out --no-render");
  EXPECT_EQ(r.status, 1) << r.err;
  const json summary = read_json(dir + "/out/summary.json");
  EXPECT_EQ(summary.at("end"), "error");
  EXPECT_FALSE(summary.at("passed").get<bool>());
  EXPECT_EQ(summary.at("error"), kNoOp);
  // No cycle of the run itself: the header only.
  EXPECT_EQ(read_file(dir + "/out/trajectory.csv").find('\n') + 1,
            read_file(dir + "/out/trajectory.csv").size());
  EXPECT_NE(read_file(dir + "/out/junit.xml")
                .find("<failure message=\"the run stopped with an "
                      "error: the EtherCAT slaves did not reach Op"),
            std::string::npos);
  EXPECT_NE(r.out.find("FAIL lossy"), std::string::npos) << r.out;
}

TEST(RunSuite, AnErrorRunIsAnErrorInTheSuitesJunitAndRunsJson) {
  const std::string dir = temporary_directory("error-suite");
  const std::string in =
      scenario_folder(dir, "in", {{"lossy", "bus:\n  loss_probability: 1\n"}, {"good", ""}});
  const CliResult r = run_cli("run " + in + " -o " + dir + "/out --no-render -j 2");
  EXPECT_EQ(r.status, 1) << r.err;
  const json runs = read_json(dir + "/out/runs.json");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].at("scenario"), "lossy");
  EXPECT_EQ(runs[1].at("end"), "error");
  EXPECT_EQ(runs[1].at("error"), kNoOp);
  EXPECT_TRUE(runs[0].at("passed").get<bool>());
  const std::string junit = read_file(dir + "/out/junit.xml");
  EXPECT_NE(junit.find("tests=\"2\" failures=\"0\" errors=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<error message=\"" + std::string(kNoOp) + "\"/>"), std::string::npos)
      << junit;
}

TEST(RunSuite, WorkersInParallelGiveTheResultsOfASerialRun) {
  const std::string dir = temporary_directory("parallel");
  const std::string in =
      scenario_folder(dir, "in",
                      {{"arc", ""},
                       {"stop", "events:\n  - {at_s: 0.3, stop: true}\n"},
                       {"jitter", "bus:\n  jitter_probability: 0.05\n  seed: 11\n"},
                       {"lost",
                        "faults:\n  - {at_s: 0.3, lose_frames_s: 0.02}\nthresholds:\n  "
                        "expected_fault: watchdog\n"}});
  const CliResult serial = run_cli("run " + in + " -o " + dir + "/j1 --no-render -j 1");
  const CliResult parallel = run_cli("run " + in + " -o " + dir + "/j3 --no-render -j 3");
  EXPECT_EQ(serial.status, 0) << serial.out << serial.err;
  EXPECT_EQ(parallel.status, 0) << parallel.out << parallel.err;
  for (const char* name : {"arc", "stop", "jitter", "lost"}) {
    EXPECT_EQ(without_wall_clock(read_json(dir + "/j1/" + name + "/summary.json")),
              without_wall_clock(read_json(dir + "/j3/" + name + "/summary.json")))
        << name;
    EXPECT_EQ(read_file(dir + "/j1/" + name + "/trajectory.csv"),
              read_file(dir + "/j3/" + name + "/trajectory.csv"))
        << name;
  }
  EXPECT_EQ(scenario_names(read_json(dir + "/j1/runs.json")),
            (std::vector<std::string>{"arc", "jitter", "lost", "stop"}));  // file name order
  EXPECT_EQ(scenario_names(read_json(dir + "/j3/runs.json")),
            scenario_names(read_json(dir + "/j1/runs.json")));
}

TEST(RunSuite, OneJunitForTheSuiteNamesTheFailedThresholdValueAndLimit) {
  const std::string dir = temporary_directory("junit");
  const std::string in =
      scenario_folder(dir, "in", {{"slow", "thresholds:\n  max_duration_s: 0.25\n"}, {"fine", ""}});
  const CliResult r = run_cli("run " + in + " -o " + dir + "/out --no-render");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("mrtsltp: check failed: 1 of 2 scenarios failed"), std::string::npos);
  const std::string junit = read_file(dir + "/out/junit.xml");
  EXPECT_NE(junit.find("tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<testcase classname=\"mrtsltp\" name=\"fine\""), std::string::npos);
  const double duration = read_json(dir + "/out/slow/summary.json").at("duration_s").get<double>();
  char expected[128];
  std::snprintf(expected, sizeof expected, "max_duration_s: value %g, limit 0.25", duration);
  EXPECT_NE(junit.find(expected), std::string::npos) << junit;
  // The passing scenario has no failure element.
  const std::size_t fine = junit.find("name=\"fine\"");
  EXPECT_EQ(junit.substr(fine, junit.find("</testcase>", fine) - fine).find("<failure"),
            std::string::npos);
}

// The specification of the assignment (docs/scale.md): part 1 + FNV-1a-64(name) mod N.
std::uint64_t expected_shard(const std::string& name, std::uint64_t count) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : name) h = (h ^ c) * 0x100000001b3ull;
  return 1 + h % count;
}

std::set<std::string> shard_names(const std::string& in, const std::string& out,
                                  const std::string& options, const std::string& environment = "") {
  const CliResult r =
      run_cli_with_environment(environment, "run " + in + " -o " + out + " --no-render " + options);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const std::vector<std::string> names = scenario_names(read_json(out + "/runs.json"));
  return {names.begin(), names.end()};
}

TEST(RunShards, ShardsAreDisjointCompleteStableAndTheEnvironmentsJobArraysAgree) {
  const std::string dir = temporary_directory("shards");
  std::filesystem::create_directories(dir + "/in");
  std::set<std::string> all;
  for (int i = 0; i < 7; ++i) {
    const std::string name = "s" + std::to_string(i);
    write_file(dir + "/in/" + name + ".yaml", arc_scenario(name));
    all.insert(name);
  }
  std::vector<std::set<std::string>> parts;
  std::set<std::string> seen;
  for (int i = 1; i <= 3; ++i) {
    parts.push_back(shard_names(dir + "/in", dir + "/out" + std::to_string(i),
                                "--shard " + std::to_string(i) + "/3"));
    for (const std::string& name : parts.back()) {
      EXPECT_TRUE(seen.insert(name).second) << name << " is in two shards";
      EXPECT_EQ(expected_shard(name, 3), static_cast<std::uint64_t>(i)) << name;
    }
  }
  EXPECT_EQ(seen, all);
  // A new scenario moves no other one.
  write_file(dir + "/in/new-one.yaml", arc_scenario("new-one"));
  const std::uint64_t part = expected_shard("new-one", 3);
  std::set<std::string> with_new = parts[part - 1];
  with_new.insert("new-one");
  EXPECT_EQ(shard_names(dir + "/in", dir + "/again", "--shard " + std::to_string(part) + "/3"),
            with_new);
  // A Kubernetes Indexed Job (0-based index) and a Slurm array (from its minimum) pick the same.
  const std::string k8s =
      "JOB_COMPLETION_INDEX=" + std::to_string(part - 1) + " MRTSLTP_SHARD_COUNT=3";
  EXPECT_EQ(shard_names(dir + "/in", dir + "/k8s", "", k8s), with_new);
  const std::string slurm = "SLURM_ARRAY_TASK_MIN=5 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_ID=" +
                            std::to_string(4 + part);
  EXPECT_EQ(shard_names(dir + "/in", dir + "/slurm", "", slurm), with_new);
  // --shard wins over the environment.
  EXPECT_EQ(
      shard_names(dir + "/in", dir + "/both", "--shard " + std::to_string(part) + "/3",
                  "JOB_COMPLETION_INDEX=" + std::to_string(part % 3) + " MRTSLTP_SHARD_COUNT=3"),
      with_new);
}

TEST(RunShards, BadShardsAndJobCountsAreRefusedNamingTheOptionOrVariable) {
  const std::string dir = temporary_directory("bad-shards");
  write_file(dir + "/a.yaml", arc_scenario("a"));
  for (const char* shard : {"0/3", "4/3", "1/0", "x", "1/", "/2", "-1/3", "1/3/5"}) {
    const CliResult r = run_cli("run " + dir + " -o " + dir + "/out --shard '" + shard + "'");
    EXPECT_EQ(r.status, 2) << shard;
    EXPECT_NE(r.err.find("mrtsltp: error: --shard: '" + std::string(shard) + "' is not I/N"),
              std::string::npos)
        << r.err;
  }
  CliResult r = run_cli_with_environment("JOB_COMPLETION_INDEX=3 MRTSLTP_SHARD_COUNT=3",
                                         "run " + dir + " -o " + dir + "/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mrtsltp: error: JOB_COMPLETION_INDEX: 3 is not below"), std::string::npos)
      << r.err;
  r = run_cli_with_environment("JOB_COMPLETION_INDEX=0", "run " + dir + " -o " + dir + "/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("MRTSLTP_SHARD_COUNT"), std::string::npos) << r.err;
  // A job count as every other whole number of the command line: its range, in one line.
  for (const char* jobs : {"-1", "4097", "1.5", "abc", "1e10"}) {
    r = run_cli("run " + dir + " -o " + dir + "/out -j " + jobs);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "mrtsltp: error: --jobs: '" + std::string(jobs) +
                         "' is not a whole number from 0 to 4096\n");
  }
  EXPECT_FALSE(file_exists(dir + "/out"));
  // A folder's option does not take an option as its name (CLI11 would: a folder --no-render).
  r = run_cli_in(dir, "run a.yaml -o --no-render");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "mrtsltp: error: --output: expected a value, got the option '--no-render'; see mrtsltp "
            "run --help\n");
  r = run_cli_in(dir, "run a.yaml -o out --baseline --no-render");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "mrtsltp: error: --baseline: expected a value, got the option '--no-render'; see "
            "mrtsltp run --help\n");
  EXPECT_FALSE(file_exists(dir + "/--no-render"));
  // Nor does any other of its options, a number's included.
  for (const char* option : {"-j", "--jobs", "--shard", "--tolerance"}) {
    r = run_cli_in(dir, "run a.yaml -o out --baseline b " + std::string(option) + " --no-render");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err,
              "mrtsltp: error: " + std::string(option == std::string("-j") ? "--jobs" : option) +
                  ": expected a value, got the option '--no-render'; see mrtsltp run --help\n");
  }
  EXPECT_FALSE(file_exists(dir + "/out"));
}

}  // namespace
}  // namespace mrtsltp::app::testing
