// Sweeps: a scenario's `sweep:` expands into one named variant per grid point, each run like a
// scenario (workers, shards) and checked with errors at the list element (docs/scenarios.md).
#include <gtest/gtest.h>

#include <set>

#include "cli_run.hpp"
#include "suite_files.hpp"

namespace mrtsltp::app::testing {
namespace {

const std::string kGrid =
    "sweep:\n"
    "  planner.filter_taps: [0, 40]\n"
    "  limits.max_acceleration_rad_s2: [20, 30, 40]\n";

TEST(Sweep, TheGridGivesOneNamedResultPerPointWithItsValues) {
  const std::string dir = temporary_directory("sweep");
  const std::string in = scenario_folder(dir, "in", {{"arc", kGrid}});
  const CliResult r = run_cli("run " + in + " -o " + dir + "/out --no-render -j 2");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json runs = read_json(dir + "/out/runs.json");
  ASSERT_EQ(runs.size(), 6u);
  std::set<std::pair<std::string, std::string>> points;
  std::set<double> durations;
  for (const nlohmann::json& run : runs) {
    const std::string taps = run.at("variant").at("planner.filter_taps").get<std::string>();
    const std::string accel =
        run.at("variant").at("limits.max_acceleration_rad_s2").get<std::string>();
    points.insert({taps, accel});
    EXPECT_EQ(run.at("scenario"), "arc-filter_taps_" + taps + "-max_acceleration_rad_s2_" + accel);
    const nlohmann::json summary =
        read_json(dir + "/out/" + run.at("directory").get<std::string>() + "/summary.json");
    EXPECT_EQ(summary.at("limits").at("max_acceleration").at(0).get<double>(), std::stod(accel));
    durations.insert(summary.at("duration_s").get<double>());
  }
  EXPECT_EQ(points.size(), 6u);
  EXPECT_GT(durations.size(), 1u);  // the swept values reached the simulation
  // `check` lists every variant.
  const CliResult check = run_cli("check " + in);
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.out.find("ok: arc-filter_taps_40-max_acceleration_rad_s2_20 ("),
            std::string::npos)
      << check.out;
}

TEST(Sweep, ShardsSplitTheVariants) {
  const std::string dir = temporary_directory("sweep-shards");
  const std::string in = scenario_folder(dir, "in", {{"arc", kGrid}});
  std::multiset<std::string> names;
  for (int i = 1; i <= 2; ++i) {
    const std::string out = dir + "/s" + std::to_string(i);
    const CliResult r =
        run_cli("run " + in + " -o " + out + " --no-render --shard " + std::to_string(i) + "/2");
    EXPECT_EQ(r.status, 0) << r.err;
    for (const std::string& n : scenario_names(read_json(out + "/runs.json"))) names.insert(n);
  }
  EXPECT_EQ(names.size(), 6u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 6u);
}

TEST(Sweep, ABadValueIsReportedAtItsListElement) {
  const std::string dir = temporary_directory("sweep-bad");
  write_file(dir + "/arc.yaml", arc_scenario("arc",
                                             "sweep:\n"
                                             "  planner.lookahead: [10, 0]\n"));
  CliResult r = run_cli("run " + dir + "/arc.yaml -o " + dir + "/out --no-render");
  EXPECT_EQ(r.status, 2);
  // Line 5, the 0 at column 27 ("  planner.lookahead: [10, 0]").
  EXPECT_NE(r.err.find("mrtsltp: error: " + dir + "/arc.yaml:5:27: planner.lookahead: "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(file_exists(dir + "/out"));
  r = run_cli("check " + dir + "/arc.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "/arc.yaml:5:27: planner.lookahead: "), std::string::npos) << r.err;

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"sweep: [1, 2]\n", ":4:8: sweep: expected a map of dotted keys to lists"},
      {"sweep:\n  planner.lookahead: []\n", ":5:3: sweep.planner.lookahead: expected a non-empty"},
      {"sweep:\n  planner.lookahead: 5\n", ":5:3: sweep.planner.lookahead: expected a non-empty"},
      {"sweep:\n  planner..lookahead: [1]\n", ":5:3: sweep.planner..lookahead: a key of dotted"},
      {"sweep:\n  name: [a, b]\n", ":5:3: sweep.name: 'name' cannot be swept"},
      {"sweep:\n  path.paper_case.x: [1]\n", "sweep.path.paper_case.x: 'paper_case' is not a map"},
      {"sweep:\n  planner.lookahed: [10]\n", "planner.lookahed: "},
  };
  for (const auto& [yaml, expected] : bad) {
    write_file(dir + "/b.yaml", arc_scenario("b", yaml));
    r = run_cli("check " + dir + "/b.yaml");
    EXPECT_EQ(r.status, 2) << yaml;
    EXPECT_NE(r.err.find(expected), std::string::npos) << yaml << r.err;
  }
}

}  // namespace
}  // namespace mrtsltp::app::testing
