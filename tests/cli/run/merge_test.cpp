// `mrtsltp merge OUT RUN_DIR...`: the shards of a suite as one runs.json, junit.xml and page,
// every scenario once; overlapping or repeated runs refused (docs/scale.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "cli_run.hpp"
#include "suite_files.hpp"

namespace mrtsltp::app::testing {
namespace {

TEST(Merge, ThreeShardsMergeIntoEveryScenarioOnceWithWorkingLinks) {
  const std::string dir = temporary_directory("merge");
  std::vector<std::pair<std::string, std::string>> scenarios;
  for (int i = 0; i < 6; ++i) scenarios.push_back({"m" + std::to_string(i), ""});
  scenarios.push_back({"slow", "thresholds:\n  max_duration_s: 0.25\n"});  // fails
  const std::string in = scenario_folder(dir, "in", scenarios);
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string out = dir + "/shard" + std::to_string(i);
    const CliResult r =
        run_cli("run " + in + " -o " + out + " --no-render --shard " + std::to_string(i) + "/3");
    EXPECT_LE(r.status, 1) << r.err;
    shards += " " + out;
  }
  const CliResult r = run_cli("merge " + dir + "/all" + shards);
  EXPECT_EQ(r.status, 1) << r.err;  // "slow" failed
  EXPECT_NE(r.out.find("merged 7 scenarios from 3 runs: 6 passed, 1 failed"), std::string::npos)
      << r.out;
  const nlohmann::json runs = read_json(dir + "/all/runs.json");
  EXPECT_EQ(scenario_names(runs),
            (std::vector<std::string>{"m0", "m1", "m2", "m3", "m4", "m5", "slow"}));
  for (const nlohmann::json& run : runs) {
    const std::string summary =
        dir + "/all/" + run.at("directory").get<std::string>() + "/summary.json";
    ASSERT_TRUE(file_exists(summary)) << summary;
    EXPECT_EQ(read_json(summary).at("scenario"), run.at("scenario"));
  }
  const std::string junit = read_file(dir + "/all/junit.xml");
  EXPECT_NE(junit.find("tests=\"7\" failures=\"1\" errors=\"0\""), std::string::npos) << junit;
  const std::string page = read_file(dir + "/all/index.html");
  // Worst first: the failed scenario is the first row.
  const std::size_t first_row = page.find("<tr class=");
  EXPECT_EQ(page.find("<tr class=\"fail\">"), first_row) << page;
  EXPECT_NE(page.find("6 of 7 passed, 1 failed"), std::string::npos);
  EXPECT_NE(page.find("href=\"../shard"), std::string::npos);  // relative links into the shards

  // Relative paths on the command line, OUT not yet there: the same links.
  const CliResult relative =
      run_cli_in(dir, "merge relative/all shard1 ./shard2 " + dir + "/shard3");
  EXPECT_EQ(relative.status, 1) << relative.err;
  for (const nlohmann::json& run : read_json(dir + "/relative/all/runs.json")) {
    const std::string directory = run.at("directory").get<std::string>();
    EXPECT_EQ(directory.rfind("../../shard", 0), 0u) << directory;
    EXPECT_TRUE(file_exists(dir + "/relative/all/" + directory + "/summary.json")) << directory;
  }
}

TEST(Merge, OverlappingOrRepeatedRunsAndFoldersWithoutRunsAreRefused) {
  const std::string dir = temporary_directory("merge-bad");
  const std::string in = scenario_folder(dir, "in", {{"a", ""}, {"b", ""}});
  ASSERT_EQ(run_cli("run " + in + " -o " + dir + "/one --no-render").status, 0);
  ASSERT_EQ(run_cli("run " + in + " -o " + dir + "/two --no-render").status, 0);
  CliResult r = run_cli("merge " + dir + "/all " + dir + "/one " + dir + "/two");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mrtsltp: error: " + dir + "/two/runs.json: scenario 'a' is also in " + dir +
                       "/one/runs.json: the runs overlap"),
            std::string::npos)
      << r.err;
  r = run_cli("merge " + dir + "/all " + dir + "/one " + dir + "/one/");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "/one/: given twice"), std::string::npos) << r.err;
  r = run_cli("merge " + dir + "/all " + dir + "/in");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "/in: no runs.json"), std::string::npos) << r.err;
  r = run_cli("merge " + dir + "/one " + dir + "/one");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is OUT itself"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/all"));
  // Valid JSON of the wrong shape: one line naming the file and the field's path, what it takes
  // and what it got (every field: tests/report/files/suite_reader_test.cpp).
  nlohmann::json runs = read_json(dir + "/one/runs.json");
  runs[1]["figures"]["duration_s"] = "0.9";
  write_file(dir + "/one/runs.json", runs.dump());
  r = run_cli("merge " + dir + "/all " + dir + "/one");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mrtsltp: error: " + dir +
                       "/one/runs.json: field 'runs[1].figures.duration_s': expected a number or "
                       "null, got a string\n");
  write_file(dir + "/one/runs.json", "[{\"scenario\": 1}]");
  r = run_cli("merge " + dir + "/all " + dir + "/one");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mrtsltp: error: " + dir +
                       "/one/runs.json: field 'runs[0].scenario': expected a string, got a "
                       "number\n");
  EXPECT_FALSE(file_exists(dir + "/all"));
}

}  // namespace
}  // namespace mrtsltp::app::testing
