// Opens a report in a real headless browser (Debian's chromium) and checks that the page renders
// with every image loaded. Skipped where chromium is not installed, except in CI (the environment
// has CI=true, as .ci/run sets it): there a missing chromium fails, so that the check cannot
// silently not run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <vector>

#include "mrtsltp/report/page/html_report.hpp"
#include "mrtsltp/report/page/suite_page.hpp"
#include "mrtsltp/report/page/sweep_report.hpp"
#include "mrtsltp/report/render/contact_sheet.hpp"
#include "mrtsltp/report/render/figure_plot.hpp"
#include "mrtsltp/report/render/png_writer.hpp"
#include "rendered_run.hpp"
#include "report_test_support.hpp"
#include "synthetic_sweep.hpp"

namespace mrtsltp::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string find_chromium() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(candidate)) {
      return candidate;
    }
  }
  return {};
}

bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

// Declares `chromium`, its path; without it the test is skipped, or fails in CI.
#define REQUIRE_CHROMIUM(chromium)                                                               \
  const std::string chromium = find_chromium();                                                  \
  if (chromium.empty()) {                                                                        \
    if (in_ci()) FAIL() << "chromium is not installed, and in CI (CI=true) this check must run"; \
    GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";                      \
  }

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return out;
  }
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), pipe)) > 0;) {
    out.append(buf, n);
  }
  ::pclose(pipe);
  return out;
}

// Opens a copy of the page at `index` (in the same directory, so relative paths resolve alike)
// with `probe` (a script) inserted at the end of its body, and returns the DOM chromium dumps.
std::string open_with_probe(const std::string& chromium, const std::string& index,
                            const std::string& probe) {
  std::ifstream in(index);
  std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  html.insert(html.rfind("</body>"), probe);
  const std::string copy = (fs::path(index).parent_path() / "probe.html").string();
  std::ofstream(copy) << html;
  const std::string dom =
      run("timeout 120 " + chromium +
          " --headless --no-sandbox --disable-gpu --allow-file-access-from-files"
          " --virtual-time-budget=10000 --dump-dom 'file://" +
          copy + "' 2>/dev/null");
  fs::remove(copy);
  return dom;
}

// With a probe that records after loading how many images decoded, their natural widths and the
// passing threshold rows.
std::string open_in_browser(const std::string& chromium, const std::string& index) {
  return open_with_probe(
      chromium, index,
      "<script>window.addEventListener('load',()=>{const im=[...document.images];"
      "document.body.dataset.loaded=im.filter(i=>i.complete&&i.naturalWidth>0).length+'/'+"
      "im.length;document.body.dataset.widths=im.map(i=>i.naturalWidth).join(',');"
      "document.body.dataset.table=document.querySelectorAll('tr.pass').length;});</script>");
}

TEST(HtmlInBrowser, ReportRendersWithEveryImageLoaded) {
  REQUIRE_CHROMIUM(chromium);
  test::ScratchDir dir;
  fs::create_directories(dir.path() / "plots");
  fs::create_directories(dir.path() / "frames");

  PlotSpec spec;
  spec.title = "Joint 1 position";
  spec.x_label = "time [s]";
  spec.y_label = "position [rad]";
  spec.series = {{"preset", colors::blue, {0.0, 1.0, 2.0}, {0.0, 1.0, 0.5}}};
  write_plot(test::plot_context(), spec, dir.file("plots/joint 1 position.png"));
  write_contact_sheet({Image(64, 36, colors::grey), Image(64, 36, colors::green)}, 2,
                      dir.file("frames/contact_sheet.png"));

  HtmlReport report;
  report.title = "browser check";
  report.thresholds = {{"max joint error", 1e-4, 5e-4, "rad", "<=", true}};
  report.sections = {{"Plots", {{"plots/joint 1 position.png", "position"}}},
                     {"Frames", {{"frames/contact_sheet.png", "contact sheet"}}}};
  const std::string index = dir.file("index.html");
  write_html_report(index, report);

  const std::string dom = open_in_browser(chromium, index);
  ASSERT_THAT(dom, HasSubstr("<h1>browser check</h1>")) << "chromium did not render the page";
  EXPECT_THAT(dom, HasSubstr("data-loaded=\"2/2\""));
  EXPECT_THAT(dom, HasSubstr("data-widths=\"1280,152\""));  // 8 + 2 * (64 + 8)
  EXPECT_THAT(dom, HasSubstr("data-table=\"1\""));
}

// The page of a whole run report, as render_run_report writes it.
TEST(HtmlInBrowser, RunReportRendersWithEveryImageLoaded) {
  REQUIRE_CHROMIUM(chromium);
  const fs::path dir = test::rendered_run().path();
  const std::string dom = open_in_browser(chromium, (dir / "index.html").string());
  ASSERT_THAT(dom, HasSubstr("<h1>Scenario synthetic-two-segments</h1>"))
      << "chromium did not render the page";
  EXPECT_THAT(dom, HasSubstr("data-loaded=\"19/19\""));  // 13 plots, 5 frames, contact sheet
  EXPECT_THAT(dom, HasSubstr("data-table=\"3\""));
}

// The suite's page: worst first as written, and sorted by a column on a click (the page's own
// script), with no request outside the page.
TEST(HtmlInBrowser, SuitePageSortsByAColumnOnAClick) {
  REQUIRE_CHROMIUM(chromium);
  test::ScratchDir dir;
  std::vector<ScenarioResult> results;
  for (const auto& [name, joint, passed] : std::vector<std::tuple<std::string, double, bool>>{
           {"b-good", 2e-4, true}, {"a-bad", 3e-3, false}, {"c-close", 9e-4, true}}) {
    ScenarioResult r;
    r.scenario = name;
    r.directory = name;
    r.passed = passed;
    r.end = "finished";
    r.figures = {{"max_joint_error_rad.overall", joint}, {"duration_s", 1.0}};
    r.thresholds = {{"max_joint_error_rad", joint, 1e-3, passed, ""}};
    results.push_back(r);
  }
  const std::string index = dir.file("index.html");
  write_suite_page(index, "Suite check", results);
  const auto names =
      "[...document.querySelectorAll('table.suite tbody tr')].map(r=>r.cells[2]"
      ".dataset.v).join(',')";
  const std::string dom = open_with_probe(
      chromium, index,
      std::string("<script>window.addEventListener('load',()=>{const b=document.body.dataset;"
                  "b.initial=") +
          names + ";const th=document.querySelectorAll('table.suite th');th[2].click();b.byname=" +
          names + ";th[3].click();th[3].click();b.byjoint=" + names + ";});</script>");
  ASSERT_THAT(dom, HasSubstr("<h1>Suite check</h1>")) << "chromium did not render the page";
  EXPECT_THAT(dom, HasSubstr("data-initial=\"a-bad,c-close,b-good\""));  // worst first
  EXPECT_THAT(dom, HasSubstr("data-byname=\"a-bad,b-good,c-close\""));
  EXPECT_THAT(dom, HasSubstr("data-byjoint=\"a-bad,c-close,b-good\""));  // descending
}

// A sweep's report, as a suite run writes it, and the suite's page linking it.
TEST(HtmlInBrowser, SweepReportRendersWithEveryImageLoaded) {
  REQUIRE_CHROMIUM(chromium);
  test::ScratchDir dir;
  const std::vector<ScenarioResult> results = test::sweep_results();
  write_sweep_reports(dir.path().string(), results);
  const std::size_t plots = 2 * (sweep_figures().size() - 1);  // no residual vibration
  const std::string dom = open_in_browser(chromium, dir.file("arc/index.html"));
  ASSERT_THAT(dom, HasSubstr("<h1>Sweep arc</h1>")) << "chromium did not render the page";
  EXPECT_THAT(dom, HasSubstr("data-loaded=\"" + std::to_string(plots) + "/" +
                             std::to_string(plots) + "\""));
  write_suite_page(dir.file("index.html"), "Suite with a sweep", results);
  const std::string suite = open_with_probe(
      chromium, dir.file("index.html"),
      "<script>window.addEventListener('load',()=>{document.body.dataset.sweeps="
      "[...document.querySelectorAll('ul.sweeps a')].map(a=>a.getAttribute('href')).join(',');"
      "});</script>");
  EXPECT_THAT(suite, HasSubstr("data-sweeps=\"arc/index.html\""));
}

}  // namespace
}  // namespace mrtsltp::report
