// The sweep report: a plot per result figure and swept parameter, one line per value of the other
// parameter, and a table of every variant (docs/scale.md, "Sweep reports").
#include "mrtsltp/report/page/sweep_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "report_test_support.hpp"
#include "synthetic_sweep.hpp"

namespace mrtsltp::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// Below the title, left of any legend: what a line across the plot must cross.
test::Region left_third(const Image& plot) { return {0, 60, plot.width / 3, plot.height}; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SweepReport, GroupsTheVariantsOfEachSweepAndNothingElse) {
  std::vector<ScenarioResult> results = test::sweep_results();
  ScenarioResult other = test::sweep_variant(5, 5);
  other.sweep = "line";
  other.variant.resize(1);
  results.push_back(other);
  const std::vector<SweepVariants> sweeps = sweeps_in(results);
  ASSERT_EQ(sweeps.size(), 2u);
  EXPECT_EQ(sweeps[0].name, "arc");
  EXPECT_EQ(sweeps[0].keys,
            std::vector<std::string>({"planner.filter_taps", "limits.max_acceleration_rad_s2"}));
  EXPECT_EQ(sweeps[0].variants, std::vector<std::size_t>({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(sweeps[1].name, "line");
  EXPECT_EQ(sweeps[1].variants, std::vector<std::size_t>({7}));
  EXPECT_TRUE(sweeps_in({results[0]}).empty());
}

// Every figure some variant has against each of the two keys, and nothing for the one no variant
// has; each plot has one line per value of the other key, in the palette's order.
TEST(SweepReport, APlotPerFigureAndParameterWithALinePerValueOfTheOther) {
  test::ScratchDir dir;
  const std::vector<ScenarioResult> results = test::sweep_results();
  const std::vector<std::string> written = write_sweep_reports(dir.path().string(), results);
  ASSERT_EQ(written, std::vector<std::string>({"arc"}));
  const fs::path report = dir.path() / "arc";
  std::set<std::string> expected;
  for (const SweepFigure& f : sweep_figures()) {
    if (f.key == "residual_vibration_mm") continue;  // no variant has one
    expected.insert(f.key + "-vs-planner.filter_taps.png");
    expected.insert(f.key + "-vs-limits.max_acceleration_rad_s2.png");
  }
  EXPECT_EQ(expected.size(), 2 * (sweep_figures().size() - 1));
  EXPECT_EQ(files_in(report / "plots"), expected);
  EXPECT_EQ(files_in(report), std::set<std::string>({"index.html", "plots"}));

  // Against filter_taps: a line per acceleration (2); against the acceleration: per taps (3).
  for (const auto& [file, lines] : std::vector<std::pair<std::string, std::size_t>>{
           {"duration_s-vs-planner.filter_taps.png", test::kSweepAccelerations.size()},
           {"duration_s-vs-limits.max_acceleration_rad_s2.png", test::kSweepTaps.size()}}) {
    const Image plot = test::read_png((report / "plots" / file).string());
    for (std::size_t i = 0; i < lines; ++i)  // in the left third, where no legend is: the line
      EXPECT_GT(test::count_near(plot, palette_color(i), left_third(plot), 12), 30)
          << file << " line " << i;
    EXPECT_EQ(test::count_near(plot, palette_color(lines), test::whole(plot), 12), 0) << file;
  }

  const std::string html = read_text(report / "index.html");
  EXPECT_THAT(html, HasSubstr("<h1>Sweep arc</h1>"));
  EXPECT_THAT(html, HasSubstr("FAIL"));  // the variants with 40 taps failed
  EXPECT_THAT(html, HasSubstr("6 (4 passed)"));
  EXPECT_THAT(html, HasSubstr("residual_vibration_mm"));  // said to have no values
  for (std::size_t i = 1; i < results.size(); ++i) {
    EXPECT_THAT(html, HasSubstr("<td>" + results[i].scenario + "</td>"));
    EXPECT_THAT(html, HasSubstr("<td>../" + results[i].directory + "</td>"));
  }
  // taps 20, acceleration 30: duration 0.7 * 1.2 + 10 / 30
  EXPECT_THAT(html, HasSubstr("<td>1.173</td>"));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("<td>line</td>")));  // not a variant
}

// Values that are not numbers are plotted against their place; a key with one value, along which
// nothing varies, is not plotted against (its lines would be single points, which mjvFigure does
// not show), nor is a line of one variant drawn.
TEST(SweepReport, ParametersThatAreNotNumbersOrHaveOneValue) {
  test::ScratchDir dir;
  std::vector<ScenarioResult> results;
  for (const char* paper_case : {"5.2-arc", "5.2-line"}) {
    ScenarioResult r = test::sweep_variant(20, 30);
    r.scenario = std::string("case-") + paper_case;
    r.directory = r.scenario;
    r.sweep = "case";
    r.variant = {{"path.paper_case", paper_case}, {"bus.seed", "7"}};
    results.push_back(r);
  }
  results[1].figures["duration_s"] = 2.0;
  results[0].figures.erase("settling_time_s");  // one variant left: no line
  write_sweep_reports(dir.path().string(), results);
  const fs::path plots = dir.path() / "case" / "plots";
  EXPECT_TRUE(fs::exists(plots / "duration_s-vs-path.paper_case.png"));
  EXPECT_FALSE(fs::exists(plots / "duration_s-vs-bus.seed.png"));
  EXPECT_FALSE(fs::exists(plots / "settling_time_s-vs-path.paper_case.png"));
  const Image plot = test::read_png((plots / "duration_s-vs-path.paper_case.png").string());
  EXPECT_GT(test::count_near(plot, palette_color(0), left_third(plot), 12), 30);
  EXPECT_EQ(test::count_near(plot, palette_color(1), test::whole(plot), 12), 0);  // one line
  EXPECT_THAT(read_text(dir.path() / "case" / "index.html"),
              HasSubstr("7 (one value: not plotted against)"));
}

TEST(SweepReport, NoSweepNoReport) {
  test::ScratchDir dir;
  EXPECT_TRUE(write_sweep_reports(dir.path().string(), {test::sweep_results()[0]}).empty());
  EXPECT_TRUE(files_in(dir.path()).empty());
}

}  // namespace
}  // namespace mrtsltp::report
