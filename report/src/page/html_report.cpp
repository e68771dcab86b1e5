#include "mrtsltp/report/page/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "html_page.hpp"
#include "html_text.hpp"
#include "mrtsltp/io/atomic_file.hpp"

namespace mrtsltp::report {

namespace {

namespace fs = std::filesystem;

// The run's and the sweep's own rules, after the shared ones (html_page.hpp).
constexpr const char* kStyle = R"(
body{max-width:1320px}
h2{margin-top:2em;border-bottom:1px solid #ddd;padding-bottom:.2em}
figure{margin:1.5em 0}figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{color:#444;margin-top:.3em}
)";

std::string number(double v) {
  if (std::isnan(v)) {
    return "NaN";
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

void check_image(const fs::path& dir, const ReportImage& image) {
  const fs::path rel(image.path);
  const bool bad = image.path.empty() || rel.is_absolute() || rel.has_root_name() ||
                   image.path.find(':') != std::string::npos ||
                   image.path.find('\\') != std::string::npos ||
                   std::any_of(rel.begin(), rel.end(), [](const fs::path& p) { return p == ".."; });
  if (bad) {
    throw std::invalid_argument("HTML report: image path '" + image.path +
                                "' must be relative and inside the report's directory");
  }
  const fs::path file = dir / rel;
  if (!fs::is_regular_file(file)) {
    throw std::invalid_argument("HTML report: image '" + image.path + "' does not exist (" +
                                file.string() + ")");
  }
}

std::string shown(const std::string& text, double value, const std::string& unit) {
  return text.empty() ? number(value) + unit : html_escape(text);
}

void write_thresholds(std::ostringstream& html, const std::vector<ThresholdRow>& rows) {
  html << "<h2>Thresholds</h2>\n<table>\n<thead><tr><th>threshold</th><th>value</th>"
          "<th></th><th>limit</th><th>result</th></tr></thead>\n<tbody>\n";
  for (const ThresholdRow& r : rows) {
    const std::string unit = r.unit.empty() ? "" : " " + html_escape(r.unit);
    html << "<tr class=\"" << (r.passed ? "pass" : "fail") << "\"><td>" << html_escape(r.name)
         << "</td><td class=\"num\">" << shown(r.value_text, r.value, unit) << "</td><td>"
         << html_escape(r.comparison) << "</td><td class=\"num\">"
         << shown(r.limit_text, r.limit, unit) << "</td><td class=\"status\">"
         << (r.passed ? "PASS" : "FAIL") << "</td></tr>\n";
  }
  html << "</tbody>\n</table>\n";
}

void write_table(std::ostringstream& html, const ReportTable& table) {
  html << "<h2>" << html_escape(table.heading) << "</h2>\n<table>\n<thead><tr>";
  for (const std::string& c : table.columns) {
    html << "<th>" << html_escape(c) << "</th>";
  }
  html << "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    html << "<tr>";
    for (const std::string& cell : row) {
      html << "<td>" << html_escape(cell) << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</tbody>\n</table>\n";
}

}  // namespace

void write_html_report(const std::string& path, const HtmlReport& report) {
  const fs::path dir = fs::path(path).parent_path();
  for (const ReportSection& section : report.sections) {
    for (const ReportImage& image : section.images) {
      check_image(dir.empty() ? fs::path(".") : dir, image);
    }
  }

  const auto passed = static_cast<std::size_t>(std::count_if(
      report.thresholds.begin(), report.thresholds.end(), [](const auto& r) { return r.passed; }));
  for (const ReportTable& table : report.tables) {
    for (const auto& row : table.rows) {
      if (row.size() != table.columns.size()) {
        throw std::invalid_argument("HTML report: a row of table '" + table.heading + "' has " +
                                    std::to_string(row.size()) + " cells for " +
                                    std::to_string(table.columns.size()) + " columns");
      }
    }
  }
  const bool verdict = report.passed.value_or(passed == report.thresholds.size());

  std::ostringstream html;
  html << html_page_start(report.title, kStyle) << "<p>" << html_verdict(verdict);
  if (!report.thresholds.empty())  // a page without thresholds (a sweep's) has its own verdict
    html << " " << passed << " of " << report.thresholds.size() << " thresholds passed";
  html << "</p>\n";
  if (!report.facts.empty()) {
    html << "<dl class=\"facts\">\n";
    for (const auto& [key, value] : report.facts) {
      html << "<dt>" << html_escape(key) << "</dt><dd>" << html_escape(value) << "</dd>\n";
    }
    html << "</dl>\n";
  }
  if (!report.thresholds.empty()) {
    write_thresholds(html, report.thresholds);
  }
  for (const ReportTable& table : report.tables) {
    write_table(html, table);
  }
  for (const ReportSection& section : report.sections) {
    html << "<h2>" << html_escape(section.heading) << "</h2>\n";
    for (const ReportImage& image : section.images) {
      html << "<figure><img src=\"" << html_escape(html_url_path(image.path)) << "\" alt=\""
           << html_escape(image.caption) << "\"><figcaption>" << html_escape(image.caption)
           << "</figcaption></figure>\n";
    }
  }
  html << "</body>\n</html>\n";
  io::write_file_atomic(path, html.str());
}

}  // namespace mrtsltp::report
