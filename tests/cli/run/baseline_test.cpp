// `mrtsltp run ... --baseline PREV_OUT`: a run worse than its baseline by more than the tolerance
// fails, a better one is reported, and both show in runs.json and junit.xml (docs/scale.md).
#include <gtest/gtest.h>

#include <algorithm>

#include "cli_run.hpp"
#include "suite_files.hpp"

namespace mrtsltp::app::testing {
namespace {

// At a tenth of the feed from 0.1 s the arc takes several times as long: a worse duration, with
// every threshold (none given but the fault check) still met.
const std::string kSlowed = "events:\n  - {at_s: 0.1, override: 0.1}\n";

const nlohmann::json& comparison(const nlohmann::json& runs, const std::string& figure) {
  for (const nlohmann::json& f : runs.at(0).at("baseline").at("figures")) {
    if (f.at("figure") == figure) return f;
  }
  throw std::runtime_error("no comparison of " + figure);
}

TEST(Baseline, AWorseRunFailsABetterOneIsReportedTheSameOnePasses) {
  const std::string dir = temporary_directory("baseline");
  const std::string normal = scenario_folder(dir, "normal", {{"arc", ""}});
  const std::string slowed = scenario_folder(dir, "slowed", {{"arc", kSlowed}});
  ASSERT_EQ(run_cli("run " + normal + " -o " + dir + "/base --no-render").status, 0);

  CliResult r =
      run_cli("run " + normal + " -o " + dir + "/same --no-render --baseline " + dir + "/base");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  nlohmann::json runs = read_json(dir + "/same/runs.json");
  EXPECT_FALSE(runs.at(0).at("baseline").at("worse").get<bool>());
  EXPECT_EQ(comparison(runs, "duration_s").at("verdict"), "same");
  EXPECT_EQ(comparison(runs, "max_joint_error_rad.overall").at("verdict"), "same");

  r = run_cli("run " + slowed + " -o " + dir + "/worse --no-render --baseline " + dir + "/base");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS arc"), std::string::npos) << r.out;  // its thresholds pass
  EXPECT_NE(r.out.find("worse than the baseline: duration_s"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("mrtsltp: check failed: 1 of 1 scenarios failed"), std::string::npos);
  runs = read_json(dir + "/worse/runs.json");
  EXPECT_TRUE(runs.at(0).at("baseline").at("worse").get<bool>());
  const nlohmann::json& duration = comparison(runs, "duration_s");
  EXPECT_EQ(duration.at("verdict"), "worse");
  const double old = duration.at("baseline").get<double>();
  EXPECT_DOUBLE_EQ(duration.at("allowed").get<double>(), old + std::max(0.1 * old, 0.002));
  const std::string junit = read_file(dir + "/worse/junit.xml");
  EXPECT_NE(junit.find("failures=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("duration_s: "), std::string::npos) << junit;
  EXPECT_NE(junit.find("is worse than the baseline's"), std::string::npos) << junit;
  EXPECT_NE(read_file(dir + "/worse/index.html").find("<tr class=\"worse\">"), std::string::npos);

  // The other way round: the duration is an improvement, reported; the exit status is 1 exactly
  // when some other figure got worse (the slowed run tracks differently, not only slower).
  r = run_cli("run " + normal + " -o " + dir + "/better --no-render --baseline " + dir +
              "/worse/runs.json");
  EXPECT_NE(r.out.find("better than the baseline: duration_s"), std::string::npos) << r.out;
  const nlohmann::json better = read_json(dir + "/better/runs.json");
  EXPECT_EQ(comparison(better, "duration_s").at("verdict"), "better");
  EXPECT_EQ(r.status, better.at(0).at("baseline").at("worse").get<bool>() ? 1 : 0) << r.out;

  // A tolerance for each figure that got worse lets the slower run pass; the one for the
  // duration alone does not.
  std::string tolerated;
  for (const nlohmann::json& f : runs.at(0).at("baseline").at("figures")) {
    if (f.at("verdict") == "worse")
      tolerated += " --tolerance " + f.at("figure").get<std::string>() + "=100";
  }
  r = run_cli("run " + slowed + " -o " + dir + "/tolerated --no-render --baseline " + dir +
              "/base" + tolerated);
  EXPECT_EQ(r.status, 0) << tolerated << "\n" << r.out << r.err;
  EXPECT_EQ(r.out.find("worse than the baseline"), std::string::npos) << r.out;
  r = run_cli("run " + slowed + " -o " + dir + "/tolerated --no-render --baseline " + dir +
              "/base --tolerance duration_s=100");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_EQ(r.out.find("worse than the baseline: duration_s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worse than the baseline: "), std::string::npos) << r.out;
}

TEST(Baseline, AScenarioTheBaselineLacksIsReportedNotFailed) {
  const std::string dir = temporary_directory("baseline-missing");
  const std::string a = scenario_folder(dir, "a", {{"arc", ""}});
  const std::string b = scenario_folder(dir, "b", {{"other", ""}});
  ASSERT_EQ(run_cli("run " + a + " -o " + dir + "/base --no-render").status, 0);
  const CliResult r =
      run_cli("run " + b + " -o " + dir + "/new --no-render --baseline " + dir + "/base");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("not in the baseline"), std::string::npos) << r.out;
  EXPECT_TRUE(read_json(dir + "/new/runs.json").at(0).at("baseline").at("missing").get<bool>());
}

TEST(Baseline, BadBaselinesAndTolerancesAreRefusedBeforeRunning) {
  const std::string dir = temporary_directory("baseline-bad");
  const std::string a = scenario_folder(dir, "a", {{"arc", ""}});
  CliResult r = run_cli("run " + a + " -o " + dir + "/out --baseline " + dir + "/nothing");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mrtsltp: error: --baseline: '" + dir + "/nothing': no runs.json there"),
            std::string::npos)
      << r.err;
  write_file(dir + "/broken.json", "{");
  r = run_cli("run " + a + " -o " + dir + "/out --baseline " + dir + "/broken.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mrtsltp: error: --baseline: " + dir + "/broken.json:1:2: not valid JSON"),
            std::string::npos)
      << r.err;
  // Valid JSON of the wrong shape: the field's path, what it takes and what it got.
  write_file(dir + "/shape.json",
             R"([{"scenario": "arc", "passed": true, "directory": "arc", "figures": {}, )"
             R"("thresholds": {"name": "max_duration_s"}}])");
  r = run_cli("run " + a + " -o " + dir + "/out --baseline " + dir + "/shape.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mrtsltp: error: --baseline: " + dir +
                       "/shape.json: field 'runs[0].thresholds': expected an array, got an "
                       "object\n");
  write_file(dir + "/empty.json", "[]");
  // A number as everywhere on the command line: decimal, nothing around it (strtod would take
  // hexadecimal and leading spaces).
  for (const char* bad : {"x", "duration_s", "=0.1", "duration_s=x", "duration_s=-1", "a=0.1,",
                          "a=0.1,nan", "a=0.1,1,2", "duration_s=0x10", "duration_s= 0.1",
                          "duration_s=0.1, 0.002", "duration_s=inf"}) {
    r = run_cli("run " + a + " -o " + dir + "/out --baseline " + dir + "/empty.json" +
                " --tolerance '" + bad + "'");
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("mrtsltp: error: --tolerance: '" + std::string(bad) +
                         "' is not FIGURE=RELATIVE[,FLOOR]"),
              std::string::npos)
        << r.err;
  }
  // A figure the comparison does not know is refused, not silently without effect: a typo (with
  // the figure it most likely meant), a name the baseline's runs lack, a figure never compared.
  write_file(dir + "/one.json",
             R"([{"scenario": "arc", "passed": true, "directory": "arc", "figures": )"
             R"({"duration_s": 1.5, "max_joint_error_rad.overall": 0.01, "wall_s": 0.2}}])");
  const struct {
    const char* tolerance;
    const char* message;
  } unknown[] = {
      // The scenario loader's rule (io::did_you_mean): a near typo, a name without its unit
      // suffix or its part; nothing for a name that only shares its start.
      {"max_joint_eror_rad.overall=0.1",
       "'max_joint_eror_rad.overall' is not a figure the baseline compares; did you mean "
       "'max_joint_error_rad.overall'? (its 2 figures are the keys of \"figures\" in its "
       "runs.json)"},
      {"max_joint_error_rad=0.1",
       "'max_joint_error_rad' is not a figure the baseline compares; did you mean "
       "'max_joint_error_rad.overall'?"},
      {"max_jont=0.1",
       "'max_jont' is not a figure the baseline compares (its 2 figures are the keys of "
       "\"figures\" in its runs.json)"},
      {"duration=0.1",
       "'duration' is not a figure the baseline compares; did you mean "
       "'duration_s'?"},
      {"bus.lost_frames=1", "'bus.lost_frames' is not a figure the baseline compares (its 2"},
      {"wall_s=1", "'wall_s' is not compared with the baseline"},
      {"max_vel_ratio=1", "'max_vel_ratio' is not compared with the baseline"}};
  for (const auto& u : unknown) {
    r = run_cli("run " + a + " -o " + dir + "/out --baseline " + dir + "/one.json" +
                " --tolerance duration_s=1 --tolerance '" + u.tolerance + "'");
    EXPECT_EQ(r.status, 2) << u.tolerance;
    EXPECT_NE(r.err.find(std::string("mrtsltp: error: --tolerance: ") + u.message),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // The empty baseline compares no figure at all.
  r = run_cli("run " + a + " -o " + dir + "/out --baseline " + dir +
              "/empty.json --tolerance duration_s=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'duration_s' is not a figure the baseline compares (its 0 figures"),
            std::string::npos)
      << r.err;
  r = run_cli("run " + a + " -o " + dir + "/out --tolerance duration_s=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--tolerance: only with --baseline"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/out"));
}

}  // namespace
}  // namespace mrtsltp::app::testing
