#include "mrtsltp/report/page/html_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mrtsltp/report/render/png_writer.hpp"
#include "report_test_support.hpp"

namespace mrtsltp::report {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;
using ::testing::HasSubstr;
using ::testing::Not;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Decodes the %XX escapes the writer puts into src attributes.
std::string url_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Values of every attr="..." in the page (the writer always quotes with double quotes).
std::vector<std::string> attribute_values(const std::string& html, const std::string& attr) {
  std::vector<std::string> values;
  const std::string key = " " + attr + "=\"";
  for (std::size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
    const std::size_t begin = at + key.size();
    values.push_back(html.substr(begin, html.find('"', begin) - begin));
  }
  return values;
}

class HtmlReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_.path() / "plots");
    fs::create_directories(dir_.path() / "frames");
    for (const char* name :
         {"plots/joint_velocity.png", "plots/joint 1 error.png", "frames/contact_sheet.png"}) {
      write_png(dir_.file(name), Image(8, 8, colors::blue));
    }
  }

  HtmlReport sample() const {
    HtmlReport r;
    r.title = "Scenario line_arc";
    r.facts = {{"duration", "2.000 s"}, {"realtime factor", "14.2"}};
    r.thresholds = {{"max joint error", 1.2e-4, 5e-4, "rad", "<=", true},
                    {"max velocity ratio", 1.02, 1.0, "", "<=", false}};
    r.sections = {{"Joint space",
                   {{"plots/joint_velocity.png", "Fig. 35-36: joint velocity, preset vs actual"},
                    {"plots/joint 1 error.png", "Fig. 39: joint 1 error"}}},
                  {"Frames", {{"frames/contact_sheet.png", "The robot at t = 0, 0.5, 1, 1.5 s"}}}};
    return r;
  }

  ScratchDir dir_;
};

TEST_F(HtmlReportTest, ReferencesOnlyFilesThatExist) {
  const std::string path = dir_.file("index.html");
  write_html_report(path, sample());
  const std::string html = read_text(path);

  const std::vector<std::string> srcs = attribute_values(html, "src");
  EXPECT_EQ(srcs.size(), 3U);
  for (const std::string& src : srcs) {
    EXPECT_TRUE(fs::is_regular_file(dir_.path() / url_decode(src))) << src;
  }
  // Nothing else is fetched: no links, scripts, or remote URLs, so it opens offline.
  EXPECT_TRUE(attribute_values(html, "href").empty());
  EXPECT_THAT(html, Not(HasSubstr("<script")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr("http")));
  EXPECT_THAT(html, Not(HasSubstr("url(")));
  EXPECT_THAT(html, HasSubstr("<style>"));
}

TEST_F(HtmlReportTest, FileNamesWithSpacesArePercentEncoded) {
  write_html_report(dir_.file("index.html"), sample());
  EXPECT_THAT(read_text(dir_.path() / "index.html"),
              HasSubstr("src=\"plots/joint%201%20error.png\""));
}

TEST_F(HtmlReportTest, SummaryTableColoursPassAndFail) {
  write_html_report(dir_.file("index.html"), sample());
  const std::string html = read_text(dir_.path() / "index.html");
  EXPECT_THAT(html, HasSubstr("<tr class=\"pass\"><td>max joint error</td>"
                              "<td class=\"num\">0.00012 rad</td><td>&lt;=</td>"
                              "<td class=\"num\">0.0005 rad</td><td class=\"status\">PASS</td>"));
  EXPECT_THAT(html, HasSubstr("<tr class=\"fail\"><td>max velocity ratio</td>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"status\">FAIL</td>"));
  EXPECT_THAT(html, HasSubstr("<span class=\"verdict fail\">FAIL</span> 1 of 2 thresholds passed"));
  EXPECT_THAT(html, HasSubstr("tr.pass td{background:"));
  EXPECT_THAT(html, HasSubstr("tr.fail td{background:"));

  HtmlReport all_pass = sample();
  all_pass.thresholds[1].passed = true;
  write_html_report(dir_.file("index.html"), all_pass);
  EXPECT_THAT(read_text(dir_.path() / "index.html"),
              HasSubstr("<span class=\"verdict pass\">PASS</span> 2 of 2 thresholds passed"));
}

TEST_F(HtmlReportTest, CaptionsAndFactsAppearEscaped) {
  HtmlReport r = sample();
  r.title = "a <b> & \"c\"";
  r.sections[0].images[0].caption = "x < y & z";
  write_html_report(dir_.file("index.html"), r);
  const std::string html = read_text(dir_.path() / "index.html");
  EXPECT_THAT(html, HasSubstr("<h1>a &lt;b&gt; &amp; &quot;c&quot;</h1>"));
  EXPECT_THAT(html, HasSubstr("<figcaption>x &lt; y &amp; z</figcaption>"));
  EXPECT_THAT(html, HasSubstr("<dt>realtime factor</dt><dd>14.2</dd>"));
  EXPECT_THAT(html, Not(HasSubstr("<b>")));
}

TEST_F(HtmlReportTest, AMissingImageIsAnErrorAndNoPageIsWritten) {
  HtmlReport r = sample();
  r.sections[1].images.push_back({"frames/t_0.50.png", "missing"});
  try {
    write_html_report(dir_.file("index.html"), r);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'frames/t_0.50.png' does not exist"));
  }
  EXPECT_FALSE(fs::exists(dir_.path() / "index.html"));
}

TEST_F(HtmlReportTest, PathsOutsideTheReportDirectoryAreRejected) {
  write_png(dir_.file("outside.png"), Image(4, 4));
  fs::create_directories(dir_.path() / "sub");
  for (const std::string bad : {"../outside.png", "/etc/passwd", "http://example.com/a.png",
                                "plots\\joint_velocity.png", ""}) {
    HtmlReport r = sample();
    r.sections[0].images = {{bad, "bad"}};
    EXPECT_THROW(write_html_report(dir_.file("sub/index.html"), r), std::invalid_argument) << bad;
  }
}

TEST_F(HtmlReportTest, TablesTextValuesAndAnExplicitVerdict) {
  HtmlReport r = sample();
  r.thresholds = {{"expected fault", 0, 0, "", "=", true, "watchdog", "watchdog"}};
  r.tables = {{"Events", {"command", "at [s]"}, {{"stop", "0.900"}, {"<resume>", "1.200"}}}};
  r.passed = false;  // e.g. the run timed out with every threshold met
  const std::string path = dir_.file("index.html");
  write_html_report(path, r);
  const std::string html = read_text(path);
  EXPECT_THAT(html, HasSubstr("<span class=\"verdict fail\">FAIL</span> 1 of 1 thresholds"));
  EXPECT_THAT(html, HasSubstr("<td class=\"num\">watchdog</td>"));
  EXPECT_THAT(html, HasSubstr("<h2>Events</h2>"));
  EXPECT_THAT(html, HasSubstr("<tr><td>&lt;resume&gt;</td><td>1.200</td></tr>"));

  r.tables[0].rows.push_back({"only one cell"});
  EXPECT_THROW(write_html_report(path, r), std::invalid_argument);
}

}  // namespace
}  // namespace mrtsltp::report
