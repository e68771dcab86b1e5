// The plumbing shared by the run's plots: file names, event markers, limit lines.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "mrtsltp/report/render/png_writer.hpp"
#include "run_plots.hpp"

namespace mrtsltp::report::detail {

ReportImage PlotSink::plot(const PlotSpec& spec, const std::string& name,
                           const std::string& caption) {
  const std::string rel = "plots/" + name + ".png";
  write_plot(ctx, spec, run_dir + "/" + rel);
  return {rel, caption};
}

ReportImage PlotSink::grid(const std::vector<PlotSpec>& panels, int columns, int width, int height,
                           const std::string& name, const std::string& caption) {
  const std::string rel = "plots/" + name + ".png";
  write_plot_grid(ctx, panels, columns, run_dir + "/" + rel, width, height);
  return {rel, caption};
}

ReportImage PlotSink::image(const Image& image, const std::string& name,
                            const std::string& caption) {
  const std::string rel = "plots/" + name + ".png";
  write_png(run_dir + "/" + rel, image);
  return {rel, caption};
}

namespace {

std::string event_label(const RunEvent& e) {
  if (e.kind == "override" && e.factor) {
    return "override " + short_number(*e.factor * 100.0) + "%";
  }
  return e.kind;
}

}  // namespace

const ThresholdRow* numeric_threshold(const RunSummary& summary, const std::string& name) {
  for (const ThresholdRow& t : summary.thresholds) {
    if (t.name == name && t.limit_text.empty()) {
      return &t;
    }
  }
  return nullptr;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

std::vector<EventMarker> run_markers(const RunSummary& summary) {
  std::vector<EventMarker> markers;
  for (const RunEvent& e : summary.events) {
    markers.push_back({event_label(e), e.time_s, colors::grey});
  }
  for (const RunFault& f : summary.faults) {
    std::string label = f.what.empty() ? "fault" : f.what;
    if (f.joint > 0) {
      label += " j" + std::to_string(f.joint);
    }
    markers.push_back({label, f.time_s, colors::red});
  }
  return markers;
}

void add_threshold(PlotSpec& spec, double limit, bool both_signs, const std::string& unit) {
  double peak = 0.0;
  for (const Series& s : spec.series) {
    for (double y : s.y) {
      peak = std::max(peak, std::abs(y));
    }
  }
  if (peak < 0.25 * limit) {
    spec.title += " (" + std::string(both_signs ? "+-" : "") + short_number(limit) + " " + unit +
                  " threshold off scale)";
  } else if (both_signs) {
    spec.limits = plus_minus("threshold", limit, unit);
  } else {
    spec.limits = {{"threshold " + short_number(limit) + " " + unit, limit}};
  }
}

std::vector<LimitLine> plus_minus(const std::string& name, double v, const std::string& unit) {
  return {{"+" + name + " " + short_number(v) + " " + unit, v}, {"-" + name, -v}};
}

}  // namespace mrtsltp::report::detail
