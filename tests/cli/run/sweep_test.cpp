// Sweeps: a scenario's `sweep:` expands into one named variant per grid point, each run like a
// scenario (workers, shards) and checked with errors at the list element (docs/scenarios.md).
#include <gtest/gtest.h>

#include <filesystem>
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

// The sweep names in the entries of runs.json, and the sweep report: every figure some variant has
// against each swept key (docs/scale.md lists the figures), linked from the suite's page.
std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> names;
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.insert(e.path().filename().string());
  return names;
}

const std::vector<std::string> kSweepFigures = {"max_joint_error_rad.overall",
                                                "max_controller_frame_joint_error_rad.overall",
                                                "max_cartesian_error_mm",
                                                "max_controller_frame_cartesian_error_mm",
                                                "max_load_side_cartesian_error_mm",
                                                "max_preset_contour_error_mm",
                                                "max_contour_error_mm",
                                                "duration_s",
                                                "demand_rest_s",
                                                "residual_vibration_mm",
                                                "settling_time_s",
                                                "max_torque_ratio"};

// The plots a report of these runs must hold: each figure that some run has, against each key.
std::set<std::string> expected_plots(const nlohmann::json& runs,
                                     const std::vector<std::string>& keys) {
  std::set<std::string> plots;
  for (const std::string& f : kSweepFigures) {
    bool some = false;
    for (const nlohmann::json& run : runs)
      some = some || (run.at("figures").contains(f) && run.at("figures").at(f).is_number());
    for (std::size_t k = 0; some && k < keys.size(); ++k)
      plots.insert(f + "-vs-" + keys[k] + ".png");
  }
  return plots;
}

const std::string kSmallGrid =
    "render:\n  enabled: false\n"  // the runs' own reports: not what is tested here
    "sweep:\n"
    "  planner.filter_taps: [0, 40]\n"
    "  limits.max_acceleration_rad_s2: [20, 30]\n";
const std::vector<std::string> kSmallGridKeys = {"planner.filter_taps",
                                                 "limits.max_acceleration_rad_s2"};

TEST(Sweep, ItsReportPlotsEveryFigureAgainstEveryParameterAndTheSuitePageLinksIt) {
  const std::string dir = temporary_directory("sweep-report");
  const std::string in = scenario_folder(dir, "in", {{"arc", kSmallGrid}, {"line", ""}});
  const CliResult r = run_cli("run " + in + " -o " + dir + "/out -j 2");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  nlohmann::json runs = read_json(dir + "/out/runs.json");
  ASSERT_EQ(runs.size(), 5u);  // 4 grid points and the plain scenario
  nlohmann::json variants = nlohmann::json::array();
  for (const nlohmann::json& run : runs) {
    if (run.at("scenario") == "line") {
      EXPECT_FALSE(run.contains("sweep"));
    } else {
      EXPECT_EQ(run.at("sweep"), "arc");
      variants.push_back(run);
    }
  }
  ASSERT_EQ(variants.size(), 4u);
  const std::set<std::string> plots = expected_plots(variants, kSmallGridKeys);
  EXPECT_GE(plots.size(), 2u * 8);  // the errors, the duration and the torque ratio at least
  EXPECT_EQ(files_in(dir + "/out/arc/plots"), plots);
  const std::string page = read_file(dir + "/out/arc/index.html");
  for (const nlohmann::json& v : variants)
    EXPECT_NE(page.find("<td>" + v.at("scenario").get<std::string>() + "</td>"), std::string::npos);
  EXPECT_NE(read_file(dir + "/out/index.html").find("<a href=\"arc/index.html\">arc</a>"),
            std::string::npos);

  // Without rendering: no report, the page says so.
  const CliResult plain = run_cli("run " + in + " -o " + dir + "/plain --no-render");
  EXPECT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(file_exists(dir + "/plain/arc"));
  EXPECT_NE(read_file(dir + "/plain/index.html").find("(no report: written without rendering)"),
            std::string::npos);
}

// Shards each report their part of the sweep; their merge reports all of it.
TEST(Sweep, AMergeOfShardsReportsTheWholeSweep) {
  const std::string dir = temporary_directory("sweep-merge");
  const std::string in = scenario_folder(dir, "in", {{"arc", kSmallGrid}});
  for (int i = 1; i <= 2; ++i) {
    const std::string out = dir + "/s" + std::to_string(i);
    const CliResult r =
        run_cli("run " + in + " -o " + out + " --no-render --shard " + std::to_string(i) + "/2");
    EXPECT_EQ(r.status, 0) << r.err;
  }
  const CliResult m = run_cli("merge " + dir + "/all " + dir + "/s1 " + dir + "/s2");
  EXPECT_EQ(m.status, 0) << m.out << m.err;
  const nlohmann::json runs = read_json(dir + "/all/runs.json");
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(files_in(dir + "/all/arc/plots"), expected_plots(runs, kSmallGridKeys));
  const std::string page = read_file(dir + "/all/arc/index.html");
  EXPECT_NE(page.find("4 (4 passed)"), std::string::npos) << page;
  for (const nlohmann::json& run : runs) {  // each row names the run's folder in its shard
    const std::string directory = run.at("directory").get<std::string>();
    EXPECT_NE(page.find("<td>../" + directory + "</td>"), std::string::npos) << directory;
  }
  const CliResult none = run_cli("merge " + dir + "/none " + dir + "/s1 --no-render");
  EXPECT_EQ(none.status, 0) << none.err;
  EXPECT_FALSE(file_exists(dir + "/none/arc"));
}

// A scenario named as a sweep would write where the sweep's report goes.
TEST(Sweep, AScenarioNamedAsASweepIsRefused) {
  const std::string dir = temporary_directory("sweep-name");
  const std::string in = scenario_folder(dir, "in", {{"arc", kSmallGrid}});
  write_file(in + "/other.yaml", arc_scenario("arc"));
  const CliResult r = run_cli("run " + in + " -o " + dir + "/out --no-render");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mrtsltp: error: " + in +
                       "/other.yaml: name: 'arc' is also the name of "
                       "the sweep in " +
                       in + "/arc.yaml (its report goes to OUTDIR/arc/)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(file_exists(dir + "/out"));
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

TEST(Sweep, AWorkerAskedForAVariantTheFileDoesNotHaveIsRefused) {
  // The suite's internal option, which a user can type too: exit 2 naming it, not exit 3.
  const std::string dir = temporary_directory("sweep-variant");
  const std::string in = scenario_folder(dir, "in", {{"arc", kGrid}});
  const CliResult r =
      run_cli("run " + in + "/arc.yaml -o " + dir + "/out --no-render --worker --variant 6");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("mrtsltp: error: --variant: 6 is not a variant of " + in +
                       "/arc.yaml, which has 6 (0 to 5)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(file_exists(dir + "/out"));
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
