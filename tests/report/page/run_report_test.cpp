// render_run_report on a synthetic run directory: every plot and frame is written with the
// content it should show, the page references exactly the files that exist, and bad run files
// are refused with the file, line and field named, before anything is written.
#include "mrtsltp/report/page/run_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "rendered_run.hpp"
#include "report_test_support.hpp"
#include "synthetic_run.hpp"

namespace mrtsltp::report {
namespace {

namespace fs = std::filesystem;
using test::count_near;
using test::count_pixels;
using test::read_png;
using test::ScratchDir;
using test::whole;
using ::testing::HasSubstr;

const std::vector<std::string> kPlots = {
    "input_positions",    "input_velocities",    "input_accelerations",
    "preset_positions",   "preset_velocities",   "preset_accelerations",
    "tracking_positions", "tracking_velocities", "joint_errors",
    "tool_path",          "cartesian_error",     "torque_ratios",
    "frame_errors"};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The files under plots/ and frames/, relative to the run directory.
std::set<std::string> images_on_disk(const fs::path& dir) {
  std::set<std::string> files;
  for (const char* sub : {"plots", "frames"}) {
    for (const auto& entry : fs::directory_iterator(dir / sub)) {
      files.insert(std::string(sub) + "/" + entry.path().filename().string());
    }
  }
  return files;
}

std::set<std::string> images_on_page(const std::string& html) {
  std::set<std::string> srcs;
  const std::string key = "<img src=\"";
  for (std::size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
    const std::size_t begin = at + key.size();
    srcs.insert(html.substr(begin, html.find('"', begin) - begin));
  }
  return srcs;
}

// Distinct colours at 4 bits per channel: a blank or flat image has a handful.
int distinct_colours(const Image& img) {
  std::set<int> seen;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    seen.insert((img.rgb[i] >> 4) << 8 | (img.rgb[i + 1] >> 4) << 4 | (img.rgb[i + 2] >> 4));
  }
  return static_cast<int>(seen.size());
}

double ink_fraction(const Image& img) {
  const int ink = count_pixels(img, whole(img), [](int r, int g, int b) {
    return r < 200 || g < 200 || b < 200;  // text, lines, markers; not the white or grid
  });
  return static_cast<double>(ink) / (img.width * img.height);
}

TEST(RunReport, WritesEveryPlotAndFrameAndNothingElse) {
  const fs::path dir = test::rendered_run().path();
  std::set<std::string> expected;
  for (const std::string& p : kPlots) {
    expected.insert("plots/" + p + ".png");
  }
  for (int k = 1; k <= 5; ++k) {  // the synthetic summary asks for five frame times
    expected.insert("frames/frame_0" + std::to_string(k) + ".png");
  }
  expected.insert("frames/contact_sheet.png");
  EXPECT_EQ(images_on_disk(dir), expected);
  EXPECT_TRUE(fs::is_regular_file(dir / "index.html"));
}

// Each plot shows the colours of what it is about (input purple, preset blue, actual green, error
// red, one hue per joint where all six share a plot), the limit lines where limits apply, and the
// event and fault markers on the run's time axis.
TEST(RunReport, PlotsShowTheirSeriesLimitsAndEvents) {
  const fs::path dir = test::rendered_run().path();
  const std::vector<Color> joints = {palette_color(0), palette_color(1), palette_color(2),
                                     palette_color(3), palette_color(4), palette_color(5)};
  const std::vector<Color> markers = {colors::grey, colors::red};
  struct Case {
    std::string plot;
    std::vector<Color> colours;  // each must cover at least `min_pixels`
    int min_pixels;
  };
  const std::vector<Case> cases = {
      {"input_positions", joints, 500},
      {"input_velocities", {colors::purple, colors::limit}, 2000},
      {"input_accelerations", {colors::purple, colors::limit}, 1000},
      {"preset_positions", joints, 500},
      {"preset_positions", markers, 100},
      {"preset_velocities", {colors::blue, colors::limit, colors::grey, colors::red}, 1000},
      {"preset_accelerations", {colors::blue, colors::limit, colors::grey}, 1000},
      {"tracking_positions", {colors::green}, 5000},
      {"tracking_positions", {colors::blue}, 100},  // under the actual; the legend's swatch
      {"tracking_velocities", {colors::green, colors::limit}, 2000},
      {"joint_errors", {colors::red, colors::limit}, 2000},
      {"tool_path", {colors::green}, 1000},
      {"tool_path", {colors::purple, colors::blue}, 100},
      {"cartesian_error",
       {palette_color(0), palette_color(1), palette_color(2), colors::limit},
       500},
      {"torque_ratios", {colors::green, colors::limit, colors::grey}, 2000},
      {"frame_errors", {colors::orange, colors::brown, colors::black, colors::blue}, 300},
  };
  for (const Case& c : cases) {
    const Image img = read_png((dir / "plots" / (c.plot + ".png")).string());
    EXPECT_GT(ink_fraction(img), 0.01) << c.plot << " looks blank";
    for (const Color& colour : c.colours) {
      EXPECT_GE(count_near(img, colour, whole(img), 30), c.min_pixels)
          << c.plot << ": too little of colour (" << colour.r << ", " << colour.g << ", "
          << colour.b << ")";
    }
  }
}

bool path_blue(int r, int g, int b) { return b > r + 100 && b > g + 30; }  // not the sky
bool path_green(int r, int g, int b) { return g > r + 60 && g > b + 40; }
bool robot_orange(int r, int g, int b) { return r > g + 60 && g > b + 20; }

// Frames show the robot and the preset path in every frame, the actual path from the second
// frame on (at t = 0 nothing has been travelled yet).
TEST(RunReport, FramesShowTheRobotAndTheToolPaths) {
  const fs::path dir = test::rendered_run().path();
  for (int k = 1; k <= 5; ++k) {
    const std::string name = "frames/frame_0" + std::to_string(k) + ".png";
    const Image img = read_png((dir / name).string());
    ASSERT_EQ(img.width, 1280) << name;
    ASSERT_EQ(img.height, 720) << name;
    EXPECT_GT(distinct_colours(img), 100) << name;
    EXPECT_GT(count_pixels(img, whole(img), robot_orange), 10000) << name;
    EXPECT_GT(count_pixels(img, whole(img), path_blue), 300) << name;
    if (k == 1) {
      EXPECT_LT(count_pixels(img, whole(img), path_green), 20) << name;
    } else {
      EXPECT_GT(count_pixels(img, whole(img), path_green), 300) << name;
    }
  }
  // Three half-size tiles (640x360) across, two rows, 8 px gaps.
  const Image sheet = read_png((dir / "frames/contact_sheet.png").string());
  EXPECT_EQ(sheet.width, 8 + 3 * (640 + 8));
  EXPECT_EQ(sheet.height, 8 + 2 * (360 + 8));
  EXPECT_GT(count_pixels(sheet, whole(sheet), robot_orange), 5 * 2500);
}

TEST(RunReport, PageReferencesExactlyTheImagesThatExistAndStatesTheVerdict) {
  const fs::path dir = test::rendered_run().path();
  const std::string html = read_text(dir / "index.html");
  EXPECT_EQ(images_on_page(html), images_on_disk(dir));
  EXPECT_EQ(html.find("http"), std::string::npos) << "the page must open offline";
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // summary.json says passed: false; one of four thresholds failed.
  EXPECT_THAT(html, HasSubstr("<span class=\"verdict fail\">FAIL</span> 3 of 4 thresholds"));
  EXPECT_THAT(html, HasSubstr("<td>max_cartesian_error_mm</td><td class=\"num\">6.5 mm</td>"));
  // A null value is told by the threshold's detail.
  EXPECT_THAT(html, HasSubstr("<td>expected_fault</td><td class=\"num\">no fault expected</td>"));
  EXPECT_THAT(html, HasSubstr("<dt>duration</dt><dd>1.580 s</dd>\n"
                              "<dt>demand at rest</dt><dd>1.500 s</dd>"));
  EXPECT_THAT(html, HasSubstr("<dt>realtime factor</dt><dd>350"));
  EXPECT_THAT(html, HasSubstr("<dt>max Cartesian error</dt><dd>6.5 mm</dd>"));
  // Events with their response after the command, faults with the 1-based joint.
  EXPECT_THAT(html, HasSubstr("<tr><td>override</td><td>0.600</td><td>0.5</td><td>20.0 ms</td>"
                              "<td>21.0 ms</td><td>100.0 ms</td></tr>"));
  EXPECT_THAT(html, HasSubstr("<td>never</td>"));
  EXPECT_THAT(html, HasSubstr("<tr><td>1.300</td><td>3</td><td>0x8611</td>"
                              "<td>following error</td></tr>"));
  EXPECT_THAT(html, HasSubstr("Fig. 16: input joint positions"));
  EXPECT_THAT(html, HasSubstr("Figs. 41-43: tool path"));
}

// Without input times (unlimited feed) there are no input rates to plot; without
// render.frame_times_s the report shows six instants from start to end.
TEST(RunReport, UnlimitedFeedAndDefaultFrameTimes) {
  ScratchDir dir;
  test::SyntheticRun run;
  run.input_times = false;
  run.frame_times_json = "[]";
  run.other_frames = false;  // and a trajectory.csv written before the other frames' columns
  test::write_synthetic_run(dir.path().string(), run);
  render_run_report(dir.path().string());
  const std::set<std::string> files = images_on_disk(dir.path());
  EXPECT_EQ(files.count("plots/frame_errors.png"), 0U);
  EXPECT_EQ(files.count("plots/torque_ratios.png"), 0U);
  EXPECT_EQ(files.count("plots/input_positions.png"), 1U);
  EXPECT_EQ(files.count("plots/input_velocities.png"), 0U);
  EXPECT_EQ(files.count("plots/input_accelerations.png"), 0U);
  for (int k = 1; k <= 6; ++k) {
    EXPECT_EQ(files.count("frames/frame_0" + std::to_string(k) + ".png"), 1U) << k;
  }
  const std::string html = read_text(dir.path() / "index.html");
  EXPECT_EQ(images_on_page(html), files);
  EXPECT_THAT(html, HasSubstr("input.csv has no times"));
  EXPECT_THAT(html, HasSubstr("t = 0.000 s"));
  EXPECT_THAT(html, HasSubstr("t = 2.000 s"));
}

// --- bad run files -------------------------------------------------------------------------

class BadRunFiles : public ::testing::Test {
 protected:
  void SetUp() override { test::write_synthetic_run(dir_.path().string()); }

  fs::path file(const std::string& name) const { return dir_.path() / name; }

  void replace(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = read_text(file(name));
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << name;
    text.replace(at, from.size(), to);
    write_text(file(name), text);
  }

  // Replaces cell `column` (0-based) of file line `line` (1-based); returns its 1-based
  // character column.
  int replace_cell(const std::string& name, int line, int column, const std::string& value) {
    std::istringstream in(read_text(file(name)));
    std::string out, text;
    int at = 0;
    for (int n = 1; std::getline(in, text); ++n) {
      if (n == line) {
        std::size_t begin = 0;
        for (int c = 0; c < column; ++c) {
          begin = text.find(',', begin) + 1;
        }
        const std::size_t end = text.find(',', begin);
        text.replace(begin, end - begin, value);
        at = static_cast<int>(begin) + 1;
      }
      out += text + "\n";
    }
    write_text(file(name), out);
    return at;
  }

  // The report must refuse with a RunReportError naming what is wrong, and write nothing.
  void expect_refused(const std::vector<std::string>& fragments) {
    try {
      render_run_report(dir_.path().string());
      ADD_FAILURE() << "no error for " << fragments.front();
    } catch (const RunReportError& e) {
      for (const std::string& f : fragments) {
        EXPECT_THAT(e.what(), HasSubstr(f));
      }
    }
    EXPECT_FALSE(fs::exists(file("index.html")));
    EXPECT_FALSE(fs::exists(file("plots")));
    EXPECT_FALSE(fs::exists(file("frames")));
  }

  ScratchDir dir_;
};

TEST_F(BadRunFiles, MissingFilesAreNamed) {
  for (const char* name : {"summary.json", "trajectory.csv", "input.csv"}) {
    SetUp();
    const std::string kept = read_text(file(name));
    fs::remove(file(name));
    expect_refused({dir_.file(name) + ": cannot open the file"});
    write_text(file(name), kept);
  }
}

TEST_F(BadRunFiles, JsonSyntaxErrorHasLineAndColumn) {
  write_text(file("summary.json"), "{\n  \"scenario\": \"x\",\n  \"model\" \"m.xml\"\n}\n");
  // nlohmann reports the position where it gave up: the end of the unexpected string.
  expect_refused({"summary.json:3:17: not valid JSON", "expected ':'"});
}

TEST_F(BadRunFiles, SummaryFieldsAreChecked) {
  replace("summary.json", "\"model\": \"", "\"modell\": \"");
  expect_refused({"summary.json: field 'model': missing"});
}

// Null is "not measured"; absent is not a run's summary.
TEST_F(BadRunFiles, SummaryWithoutADurationIsRefused) {
  replace("summary.json", "\"duration_s\": ", "\"duration\": ");
  expect_refused({"summary.json: field 'duration_s': missing"});
}

TEST_F(BadRunFiles, SummaryArraysHaveOneEntryPerAxis) {
  replace("summary.json", "\"max_velocity\": [", "\"max_velocity\": [1.0, ");
  expect_refused(
      {"field 'limits.max_velocity': expected an array of 6 numbers, got an array of 7"});
}

TEST_F(BadRunFiles, SummaryTypesAreChecked) {
  replace("summary.json", "\"value\": 6.5, \"passed\": false",
          "\"value\": 6.5, \"passed\": \"no\"");
  expect_refused({"field 'thresholds[1].passed': expected true or false, got a string"});
}

TEST_F(BadRunFiles, NegativeFrameTime) {
  replace("summary.json", "[0.0, 0.5,", "[-0.5, 0.5,");
  expect_refused({"field 'render.frame_times_s[0]': negative time"});
}

TEST_F(BadRunFiles, CsvCellThatIsNotANumber) {
  const int column = replace_cell("trajectory.csv", 17, 2, "abc");
  expect_refused({"trajectory.csv:17:" + std::to_string(column) +
                  ": field 'cmd_q2': 'abc' is not "
                  "a number"});
}

TEST_F(BadRunFiles, CsvMissingColumn) {
  replace("trajectory.csv", ",act_z,", ",act_w,");
  expect_refused({"trajectory.csv:1: field 'act_z': missing column in the header"});
}

// The other frames' columns come all together or not at all.
TEST_F(BadRunFiles, CsvWithSomeOfTheOtherFramesColumns) {
  replace("trajectory.csv", ",torque3,", ",torque_3,");
  expect_refused({"trajectory.csv:1: field 'torque3': missing column in the header"});
}

TEST_F(BadRunFiles, CsvRaggedRow) {
  replace_cell("trajectory.csv", 5, 3, "1,2");
  expect_refused({"trajectory.csv:5: 40 cells, the header has 39"});
}

TEST_F(BadRunFiles, CsvTimeThatDoesNotIncrease) {
  replace_cell("trajectory.csv", 9, 0, "0.001");
  expect_refused({"trajectory.csv:9:1: field 't': does not increase"});
}

TEST_F(BadRunFiles, InputTimesOnSomeRowsOnly) {
  for (int line = 2; line <= 4; ++line) {
    replace_cell("input.csv", line, 0, "");
  }
  expect_refused({"input.csv:5:1: field 't': a time on some rows only"});
}

TEST_F(BadRunFiles, ModelThatCannotBeLoaded) {
  replace("summary.json", "\"model\": \"", "\"model\": \"/nonexistent");
  expect_refused({"/nonexistent", "cannot load the model named by summary.json"});
}

TEST_F(BadRunFiles, ModelWithoutTheRobotsJoints) {
  write_text(file("arm.xml"),
             "<mujoco><worldbody><body><joint name=\"a\"/><geom size=\"0.1\"/></body>"
             "</worldbody></mujoco>");
  std::string summary = read_text(file("summary.json"));
  const std::size_t begin = summary.find("\"model\": \"") + 10;
  summary.replace(begin, summary.find('"', begin) - begin, "arm.xml");  // relative: to the run
  write_text(file("summary.json"), summary);
  expect_refused({"arm.xml: the model has no hinge joint 'j1'"});
}

TEST_F(BadRunFiles, ModelWhoseOffscreenBufferIsTooSmall) {
  std::string model = read_text(std::string(MRTSLTP_MODELS_DIR) + "/robot6.xml");
  const std::string wide = "offwidth=\"1280\"";
  model.replace(model.find(wide), wide.size(), "offwidth=\"640\"");
  write_text(file("small.xml"), model);
  replace("summary.json", "\"model\": \"" + std::string(MRTSLTP_MODELS_DIR) + "/robot6.xml",
          "\"model\": \"small.xml");
  expect_refused({"small.xml: the offscreen buffer 640x720 is smaller than the report's 1280x720",
                  "offwidth"});
}

}  // namespace
}  // namespace mrtsltp::report
