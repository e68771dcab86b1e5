// The run's report page: one index.html that opens offline in any browser.
//
// Images are referenced by relative path (plots/*.png, frames/*.png next to the page) rather than
// embedded as base64: the run directory already holds those PNGs by contract, so embedding would
// store every image twice and a third larger, make the page several megabytes to parse before
// anything shows, and hide the images from tools that diff or view them on their own. The page
// has no scripts and no external resources (CSS is inline), so copying the directory is enough to
// share a report.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mrtsltp::report {

struct ThresholdRow {
  std::string name;               // e.g. "max joint error, axis 3"
  double value = 0.0;             // measured
  double limit = 0.0;             // allowed
  std::string unit;               // e.g. "rad"; shown with both numbers
  std::string comparison = "<=";  // how value is held against limit, shown between them
  bool passed = false;            // decided by the caller, which knows the comparison
  // Shown instead of the number when not empty: thresholds that are not numbers (an expected
  // fault such as "following_error") or were never measured ("-").
  std::string value_text = {};
  std::string limit_text = {};
};

struct ReportImage {
  std::string path;     // relative to the page, e.g. "plots/joint_velocity.png"
  std::string caption;  // e.g. "Fig. 35-36: preset vs actual joint velocity"
};

// A plain table of text, e.g. the run's events and their response times.
struct ReportTable {
  std::string heading;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // each as many cells as columns
};

struct ReportSection {
  std::string heading;  // e.g. "Joint space"
  std::vector<ReportImage> images;
};

struct HtmlReport {
  std::string title;                                       // e.g. "Scenario line_arc"
  std::vector<std::pair<std::string, std::string>> facts;  // e.g. {"duration", "2.000 s"}
  std::vector<ThresholdRow> thresholds;                    // shown with PASS or FAIL each
  std::vector<ReportSection> sections;
  std::vector<ReportTable> tables = {};  // after the thresholds, before the images
  // The verdict, when it rests on more than the thresholds (a run that timed out fails with every
  // threshold met); unset: PASS iff every threshold passed.
  std::optional<bool> passed = {};
};

// Writes the page atomically to `path` (normally OUTDIR/index.html). Every image path must be
// relative, inside the page's directory (no "..", no scheme) and name an existing file there,
// so the page never shows a broken image; otherwise std::invalid_argument names the image. A
// table row with a different number of cells than columns is an std::invalid_argument too.
void write_html_report(const std::string& path, const HtmlReport& report);

}  // namespace mrtsltp::report
