#include "mrtsltp/report/page/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "mrtsltp/report/page/html_report.hpp"
#include "mrtsltp/report/render/figure_plot.hpp"

namespace mrtsltp::report {

namespace {

namespace fs = std::filesystem;

// Each plot is one panel of this size; the context needs a buffer at least as large.
constexpr int kPlotWidth = 960;
constexpr int kPlotHeight = 540;

std::string general(double v) {
  if (!std::isfinite(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// A value of a swept key as a number, when its YAML text is one.
bool as_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

std::string file_safe(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    out += safe ? c : '_';
  }
  return out;
}

std::string value_of(const ScenarioResult& r, const std::string& key) {
  for (const auto& [k, v] : r.variant) {
    if (k == key) return v;
  }
  return "";
}

// The x axis of one swept key: a position for each of its values.
struct Axis {
  std::vector<std::string> values;  // in order of appearance
  std::map<std::string, double> x;  // value -> its position
  std::string label;
};

Axis axis_of(const std::string& key, const std::vector<const ScenarioResult*>& variants) {
  Axis axis;
  std::vector<std::string>& values = axis.values;
  bool numeric = true;
  for (const ScenarioResult* r : variants) {
    const std::string v = value_of(*r, key);
    if (std::find(values.begin(), values.end(), v) != values.end()) continue;
    values.push_back(v);
    double number = 0;
    numeric = numeric && as_number(v, number);
  }
  axis.label = key;
  for (std::size_t i = 0; i < values.size(); ++i) {
    double number = static_cast<double>(i);
    if (numeric) {
      as_number(values[i], number);
    } else {
      axis.label += std::string(i == 0 ? " (" : ", ") + std::to_string(i) + " = " + values[i];
    }
    axis.x[values[i]] = number;
  }
  if (!numeric) axis.label += ")";
  return axis;
}

// The figure against `key`: one series per combination of the other keys' values, its points in
// the order of x; points without a value (null in summary.json) left out, and a series of fewer
// than two points. Empty when no line is left.
std::vector<Series> series_against(const SweepFigure& shown, const std::string& key,
                                   const std::vector<std::string>& keys,
                                   const std::vector<const ScenarioResult*>& variants,
                                   const Axis& axis) {
  std::map<std::string, std::vector<std::pair<double, double>>> lines;  // others -> points
  std::vector<std::string> order;
  for (const ScenarioResult* r : variants) {
    std::string others;
    for (const std::string& k : keys) {
      if (k != key) others += (others.empty() ? "" : ", ") + k + " = " + value_of(*r, k);
    }
    if (!lines.count(others)) order.push_back(others);
    auto& points = lines[others];
    const double y = figure(*r, shown.key) * shown.scale;
    if (std::isfinite(y)) points.emplace_back(axis.x.at(value_of(*r, key)), y);
  }
  std::vector<Series> series;
  for (const std::string& others : order) {
    auto& points = lines[others];
    // mjvFigure draws lines: a lone point would not show (the table holds its value).
    if (points.size() < 2) continue;
    std::sort(points.begin(), points.end());
    Series s{others.empty() ? shown.label : others, palette_color(series.size()), {}, {}};
    for (const auto& [x, y] : points) s.x.push_back(x), s.y.push_back(y);
    series.push_back(std::move(s));
    if (series.size() == static_cast<std::size_t>(mjMAXLINE)) break;  // mjvFigure's most lines
  }
  return series;
}

std::string status_of(const ScenarioResult& r) {
  if (r.end == "error") return "error";
  if (!r.passed) return "fail";
  if (r.baseline.worse()) return "worse";
  return "pass";
}

}  // namespace

std::vector<SweepVariants> sweeps_in(const std::vector<ScenarioResult>& results) {
  std::map<std::string, SweepVariants> by_name;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ScenarioResult& r = results[i];
    if (r.sweep.empty()) continue;
    SweepVariants& s = by_name[r.sweep];
    s.name = r.sweep;
    for (const auto& [key, value] : r.variant) {
      if (std::find(s.keys.begin(), s.keys.end(), key) == s.keys.end()) s.keys.push_back(key);
    }
    s.variants.push_back(i);
  }
  std::vector<SweepVariants> sweeps;
  for (auto& [name, s] : by_name) sweeps.push_back(std::move(s));
  return sweeps;
}

const std::vector<SweepFigure>& sweep_figures() {
  static const std::vector<SweepFigure> figures = {
      {"max_joint_error_rad.overall", "max joint error, drive frame [mrad]", 1e3},
      {"max_controller_frame_joint_error_rad.overall", "max joint error, controller frame [mrad]",
       1e3},
      {"max_cartesian_error_mm", "max tool error, drive frame [mm]", 1},
      {"max_controller_frame_cartesian_error_mm", "max tool error, controller frame [mm]", 1},
      {"max_load_side_cartesian_error_mm", "max tool error, load side [mm]", 1},
      {"max_preset_contour_error_mm", "max contour error of the preset [mm]", 1},
      {"max_contour_error_mm", "max contour error, load side [mm]", 1},
      {"duration_s", "duration [s]", 1},
      {"demand_rest_s", "demand at rest [s]", 1},
      {"residual_vibration_mm", "residual vibration [mm]", 1},
      {"settling_time_s", "settling time [s]", 1},
      {"max_torque_ratio", "max torque ratio (largest joint)", 1},
  };
  return figures;
}

void write_sweep_report(OffscreenContext& context, const std::string& directory,
                        const std::string& suite_directory, const SweepVariants& sweep,
                        const std::vector<ScenarioResult>& results) {
  std::vector<const ScenarioResult*> variants;
  for (std::size_t i : sweep.variants) variants.push_back(&results.at(i));
  std::map<std::string, Axis> axes;
  for (const std::string& key : sweep.keys) axes[key] = axis_of(key, variants);
  fs::create_directories(fs::path(directory) / "plots");

  HtmlReport page;
  page.title = "Sweep " + sweep.name;
  std::size_t ok = 0;
  for (const ScenarioResult* r : variants) ok += r->ok();
  page.passed = ok == variants.size();
  page.facts.emplace_back("variants",
                          std::to_string(variants.size()) + " (" + std::to_string(ok) + " passed)");
  for (const std::string& key : sweep.keys) {
    if (axes[key].values.size() < 2) {
      page.facts.emplace_back(key, axes[key].values.front() + " (one value: not plotted against)");
      continue;
    }
    std::string values;
    for (const std::string& value : axes[key].values)
      values += (values.empty() ? "" : ", ") + value;
    page.facts.emplace_back(key, values);
  }
  // FIGURE-vs-KEY.png, both as file names can hold them; "-2", "-3", ... when that leaves two
  // alike.
  std::map<std::string, std::string> plot_names;  // figure key + "\n" + swept key -> file name
  std::set<std::string> taken;
  for (const SweepFigure& f : sweep_figures()) {
    for (const std::string& key : sweep.keys) {
      const std::string stem = file_safe(f.key) + "-vs-" + file_safe(key);
      std::string name = stem + ".png";
      for (int n = 2; !taken.insert(name).second; ++n)
        name = stem + "-" + std::to_string(n) + ".png";
      plot_names[f.key + "\n" + key] = name;
    }
  }
  std::string without;
  for (const SweepFigure& f : sweep_figures()) {
    ReportSection section{f.label, {}};
    for (const std::string& key : sweep.keys) {
      if (axes[key].values.size() < 2) continue;  // nothing varies along it
      PlotSpec spec;
      spec.title = "against " + key;
      spec.x_label = axes[key].label;
      spec.y_label = f.label;
      spec.series = series_against(f, key, sweep.keys, variants, axes[key]);
      if (spec.series.empty()) continue;
      const std::string image = "plots/" + plot_names.at(f.key + "\n" + key);
      write_plot(context, spec, (fs::path(directory) / image).string(), kPlotWidth, kPlotHeight);
      section.images.push_back({image, f.label + " against " + key});
    }
    if (section.images.empty()) {
      without += (without.empty() ? "" : ", ") + f.key;
    } else {
      page.sections.push_back(std::move(section));
    }
  }
  if (!without.empty())
    page.facts.emplace_back("not plotted (no line of two variants with a value)", without);

  ReportTable table{"Every variant", {"variant"}, {}};
  for (const std::string& key : sweep.keys) table.columns.push_back(key);
  table.columns.push_back("status");
  for (const SweepFigure& f : sweep_figures()) table.columns.push_back(f.label);
  table.columns.push_back("run");
  for (const ScenarioResult* r : variants) {
    std::vector<std::string> row = {r->scenario};
    for (const std::string& key : sweep.keys) row.push_back(value_of(*r, key));
    row.push_back(status_of(*r));
    for (const SweepFigure& f : sweep_figures())
      row.push_back(general(figure(*r, f.key) * f.scale));
    row.push_back(
        fs::relative(fs::path(suite_directory) / r->directory, directory).generic_string());
    table.rows.push_back(std::move(row));
  }
  page.tables.push_back(std::move(table));
  write_html_report((fs::path(directory) / "index.html").string(), page);
}

std::vector<std::string> write_sweep_reports(const std::string& suite_directory,
                                             const std::vector<ScenarioResult>& results) {
  const std::vector<SweepVariants> sweeps = sweeps_in(results);
  std::vector<std::string> names;
  if (sweeps.empty()) return names;
  OffscreenContext context = OffscreenContext::for_plots(kPlotWidth, kPlotHeight);
  for (const SweepVariants& sweep : sweeps) {
    write_sweep_report(context, (fs::path(suite_directory) / sweep.name).string(), suite_directory,
                       sweep, results);
    names.push_back(sweep.name);
  }
  return names;
}

}  // namespace mrtsltp::report
