#include "mrtsltp/report/page/suite_page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "html_page.hpp"
#include "html_text.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/report/page/sweep_report.hpp"

namespace mrtsltp::report {

namespace {

namespace fs = std::filesystem;

// The suite's own rules, after the shared ones (html_page.hpp): sortable columns, and the rows
// that end in an error or are worse than the baseline.
constexpr const char* kStyle = R"(
body{max-width:1500px}
th,td{padding:.35em .6em;vertical-align:top}
th{cursor:pointer;user-select:none}th:hover{background:#e6e6e6}
tr.error td{background:#ffebee}tr.worse td{background:#fff8e1}
tr.error td.status{color:#b71c1c}tr.worse td.status{color:#8d6e00}
td.notes{max-width:40em;font-size:.9em}
)";

// Sorting by a column: its cells' data-v, as numbers when every one is a number; a second click
// reverses. Empty values sort last.
constexpr const char* kSortScript = R"(
document.querySelectorAll('table.suite th').forEach((th,col)=>{th.addEventListener('click',()=>{
const body=th.closest('table').tBodies[0];const rows=[...body.rows];
const up=th.dataset.dir!=='up';th.closest('tr').querySelectorAll('th').forEach(h=>delete h.dataset.dir);
th.dataset.dir=up?'up':'down';const v=r=>r.cells[col].dataset.v??'';
const numeric=rows.every(r=>v(r)===''||!isNaN(parseFloat(v(r))));
rows.sort((a,b)=>{const x=v(a),y=v(b);if(x===''||y==='')return (x==='')-(y==='');
const c=numeric?parseFloat(x)-parseFloat(y):x.localeCompare(y);return up?c:-c;});
rows.forEach(r=>body.appendChild(r));});});
)";

enum class Status { Error = 0, Fail = 1, Worse = 2, Pass = 3 };

Status status_of(const ScenarioResult& r) {
  if (r.end == "error") return Status::Error;
  if (!r.passed) return Status::Fail;
  if (r.baseline.worse()) return Status::Worse;
  return Status::Pass;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::Error: return "error";
    case Status::Fail: return "fail";
    case Status::Worse: return "worse";
    case Status::Pass: return "pass";
  }
  return "";
}

// How close the run came to its thresholds: the largest value / limit of the numeric ones.
double closeness(const ScenarioResult& r) {
  double worst = 0;
  for (const ThresholdOutcome& t : r.thresholds) {
    if (std::isfinite(t.value) && std::isfinite(t.limit) && t.limit > 0)
      worst = std::max(worst, t.value / t.limit);
  }
  return worst;
}

std::string format(const char* f, double v) {
  if (!std::isfinite(v)) return "";
  char text[64];
  std::snprintf(text, sizeof text, f, v);
  return text;
}

std::string exact(double v) {
  if (!std::isfinite(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// One cell: `shown` is HTML, `sort_value` the text the sorting compares.
void cell(std::ostringstream& html, const std::string& css_class, const std::string& sort_value,
          const std::string& shown) {
  html << "<td" << (css_class.empty() ? "" : " class=\"" + css_class + "\"") << " data-v=\""
       << html_escape(sort_value) << "\">" << shown << "</td>";
}

std::string notes(const ScenarioResult& r) {
  std::string out;
  auto add = [&out](const std::string& line) { out += (out.empty() ? "" : "<br>") + line; };
  if (!r.error.empty()) add("error: " + html_escape(r.error));
  for (const ThresholdOutcome& t : r.thresholds) {
    if (!t.passed && t.name != "completes") add(html_escape(t.name + ": " + t.detail));
  }
  for (const FigureComparison& f : r.baseline.figures) {
    if (f.verdict == FigureComparison::Verdict::Same) continue;
    const bool worse = f.verdict == FigureComparison::Verdict::Worse;
    add(html_escape(f.figure + (worse ? " worse: " : " better: ") + format("%.4g", f.value) +
                    " (baseline " + format("%.4g", f.baseline) +
                    (worse ? ", at most " + format("%.4g", f.allowed) : std::string()) + ")"));
  }
  if (r.baseline.missing) add("not in the baseline");
  return out;
}

// The suite's sweeps, each linked to its report (DIR/NAME/index.html) when it is there (not with
// --no-render).
std::string sweeps_list(const fs::path& dir, const std::vector<ScenarioResult>& results) {
  const std::vector<SweepVariants> sweeps = sweeps_in(results);
  if (sweeps.empty()) return "";
  std::string html = "<h2>Sweeps</h2>\n<ul class=\"sweeps\">\n";
  for (const SweepVariants& s : sweeps) {
    std::string keys;
    for (const std::string& k : s.keys) keys += (keys.empty() ? "" : ", ") + k;
    const std::string what =
        ": " + std::to_string(s.variants.size()) + " variants of " + html_escape(keys);
    if (fs::exists(dir / s.name / "index.html")) {
      html += "<li><a href=\"" + html_escape(html_url_path(s.name + "/index.html")) + "\">" +
              html_escape(s.name) + "</a>" + what + "</li>\n";
    } else {
      html +=
          "<li>" + html_escape(s.name) + what + " (no report: written without rendering)</li>\n";
    }
  }
  return html + "</ul>\n";
}

}  // namespace

std::vector<std::size_t> worst_first(const std::vector<ScenarioResult>& results) {
  std::vector<std::size_t> order(results.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const ScenarioResult &x = results[a], &y = results[b];
    const Status sx = status_of(x), sy = status_of(y);
    if (sx != sy) return sx < sy;
    const double cx = closeness(x), cy = closeness(y);
    if (cx != cy) return cx > cy;
    return x.scenario < y.scenario;
  });
  return order;
}

void write_suite_page(const std::string& path, const std::string& title,
                      const std::vector<ScenarioResult>& results) {
  const fs::path dir =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  int counts[4] = {0, 0, 0, 0};
  int better = 0;
  double simulated = 0, wall = 0;
  for (const ScenarioResult& r : results) {
    ++counts[static_cast<int>(status_of(r))];
    for (const FigureComparison& f : r.baseline.figures)
      better += f.verdict == FigureComparison::Verdict::Better;
    if (std::isfinite(figure(r, "duration_s"))) simulated += figure(r, "duration_s");
    if (std::isfinite(figure(r, "wall_s"))) wall += figure(r, "wall_s");
  }
  const bool passed = counts[static_cast<int>(Status::Pass)] == static_cast<int>(results.size());
  std::ostringstream html;
  html << html_page_start(title, kStyle) << "<p>" << html_verdict(passed) << " <span id=\"counts\">"
       << counts[static_cast<int>(Status::Pass)] << " of " << results.size() << " passed, "
       << counts[static_cast<int>(Status::Fail)] << " failed, "
       << counts[static_cast<int>(Status::Error)] << " stopped with an error, "
       << counts[static_cast<int>(Status::Worse)] << " worse than the baseline</span></p>\n"
       << "<dl class=\"facts\">\n<dt>simulated</dt><dd>" << format("%.3f", simulated)
       << " s in all</dd>\n<dt>simulation wall time</dt><dd>" << format("%.3f", wall)
       << " s in all (without rendering and start-up)</dd>\n";
  if (better > 0) html << "<dt>better than the baseline</dt><dd>" << better << " figures</dd>\n";
  html << "</dl>\n"
       << sweeps_list(dir, results)
       << "<table class=\"suite\">\n<thead><tr><th>#</th><th>status</th><th>scenario</th>"
       << "<th>joint error [mrad]</th><th>tool error [mm]</th><th>duration [s]</th>"
       << "<th>real-time factor</th><th>end</th><th>what failed, what changed</th>"
       << "<th>report</th></tr></thead>\n<tbody>\n";
  const std::vector<std::size_t> order = worst_first(results);
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const ScenarioResult& r = results[order[rank]];
    const Status s = status_of(r);
    const double joint_mrad = figure(r, "max_joint_error_rad.overall") * 1e3;
    const double tool_mm = figure(r, "max_cartesian_error_mm");
    const double duration = figure(r, "duration_s");
    const double rtf = figure(r, "realtime_factor");
    std::string name = html_escape(r.scenario);
    for (const auto& [key, value] : r.variant)
      name += "<br><small>" + html_escape(key + " = " + value) + "</small>";
    const std::string report = fs::exists(dir / r.directory / "index.html")
                                   ? r.directory + "/index.html"
                                   : r.directory + "/summary.json";
    html << "<tr class=\"" << status_name(s) << "\">";
    cell(html, "num", std::to_string(rank + 1), std::to_string(rank + 1));
    cell(html, "status", std::to_string(static_cast<int>(s)), status_name(s));
    cell(html, "", r.scenario, name);
    cell(html, "num", exact(joint_mrad), format("%.4g", joint_mrad));
    cell(html, "num", exact(tool_mm), format("%.4g", tool_mm));
    cell(html, "num", exact(duration), format("%.3f", duration));
    cell(html, "num", exact(rtf), format("%.0f", rtf));
    cell(html, "", r.end, html_escape(r.end));
    cell(html, "notes", "", notes(r));
    cell(html, "", r.directory,
         "<a href=\"" + html_escape(html_url_path(report)) + "\">" + html_escape(report) + "</a>");
    html << "</tr>\n";
  }
  html << "</tbody>\n</table>\n<script>" << kSortScript << "</script>\n</body>\n</html>\n";
  io::write_file_atomic(path, html.str());
}

}  // namespace mrtsltp::report
