// Task-space plots of a run, after the paper's Figs. 41-44: the tool path as planned from the
// input (forward kinematics of input.csv), as preset and as travelled, in two orthogonal views
// drawn to scale, and the distance between preset and actual tool centre over time.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "mrtsltp/robot/kinematics.hpp"
#include "run_plots.hpp"

namespace mrtsltp::report::detail {

namespace {

// The input positions through the paper robot's kinematics (the same model as the recorder's
// cmd_x..z and act_x..z), mm.
XyzSignals initial_path(const RunInput& in) {
  XyzSignals xyz;
  for (std::size_t i = 0; i < in.q[0].size(); ++i) {
    robot::Vector6d q;
    for (int j = 0; j < kAxes; ++j) {
      q[j] = in.q[j][i];
    }
    const Eigen::Vector3d p = robot::forward_kinematics(robot::paper_robot(), q).translation();
    for (int k = 0; k < 3; ++k) {
      xyz[k].push_back(p[k]);
    }
  }
  return xyz;
}

const char* const kAxisNames[] = {"x", "y", "z"};

// One view of the three paths: coordinate `h` across, `v` up, one scale for both.
PlotSpec view(int h, int v, const XyzSignals& initial, const RunTrajectory& tr) {
  PlotSpec spec;
  spec.title = std::string("Tool path, ") + kAxisNames[h] + "-" + kAxisNames[v] + " projection";
  spec.x_label = std::string(kAxisNames[h]) + " [mm]";
  spec.y_label = std::string(kAxisNames[v]) + " [mm]";
  spec.equal_aspect = true;
  spec.series = {{"initial (input)", kInputColor, initial[h], initial[v]},
                 {"preset", kPresetColor, tr.cmd_xyz[h], tr.cmd_xyz[v]},
                 {"actual", kActualColor, tr.act_xyz[h], tr.act_xyz[v]}};
  return spec;
}

// The coordinates in order of the preset path's extent, largest first. The first two span the
// plane that shows the path's shape best; the first and the last see it edge-on, where any
// departure from that plane shows. (A fixed top and front view would show the paper's line,
// which lies in a y-z plane, as two slivers.)
std::array<int, 3> by_extent(const RunTrajectory& tr) {
  std::array<double, 3> extent{};
  for (int k = 0; k < 3; ++k) {
    const auto [lo, hi] = std::minmax_element(tr.cmd_xyz[k].begin(), tr.cmd_xyz[k].end());
    extent[k] = *hi - *lo;
  }
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return extent[a] > extent[b]; });
  return order;
}

// Two views in one image. Drawn to scale, each view's pane takes the shape of its data, so each
// is rendered as large as the buffer allows, trimmed to what it drew, and the two are set side by
// side, or one above the other when they would be too wide for the page. One legend serves both.
Image tool_path_views(OffscreenContext& ctx, const XyzSignals& initial, const RunTrajectory& tr) {
  constexpr int kMargin = 12;
  constexpr int kMaxWidth = 1920;
  const std::array<int, 3> axes = by_extent(tr);
  PlotSpec shape = view(axes[0], axes[1], initial, tr);
  PlotSpec edge_on = view(axes[0], axes[2], initial, tr);
  shape.legend = LegendPlacement::none;
  const int w = std::min(1280, ctx.buffer_width());
  const int h = std::min(720, ctx.buffer_height());
  const Image a = trimmed(render_plot(ctx, shape, w, h), colors::white, kMargin);
  const Image b = trimmed(render_plot(ctx, edge_on, w, h), colors::white, kMargin);
  const bool side_by_side = a.width + b.width <= kMaxWidth;
  Image out(side_by_side ? a.width + b.width : std::max(a.width, b.width),
            side_by_side ? std::max(a.height, b.height) : a.height + b.height);
  out.blit(a, 0, 0);
  out.blit(b, side_by_side ? a.width : 0, side_by_side ? 0 : a.height);
  return out;
}

// The distance between two tool-centre signals per sample, mm.
std::vector<double> distance(const XyzSignals& a, const XyzSignals& b) {
  std::vector<double> d(a[0].size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    d[i] = std::hypot(a[0][i] - b[0][i], a[1][i] - b[1][i], a[2][i] - b[2][i]);
  }
  return d;
}

// The samples where `y` was measured (not NaN): a series for the plot.
Series measured(const std::string& name, Color color, const std::vector<double>& t,
                const std::vector<double>& y) {
  Series s{name, color, {}, {}};
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::isfinite(y[i])) {
      s.x.push_back(t[i]);
      s.y.push_back(y[i]);
    }
  }
  return s;
}

// The tool's errors in every frame over time (docs/run-output.md defines each).
PlotSpec frame_errors(const RunTrajectory& tr, const RunSummary& s) {
  PlotSpec spec;
  spec.title = "Tool centre errors in every frame";
  spec.x_label = "time [s]";
  spec.y_label = "[mm]";
  // The controller frame over the planned rows: after a fault the preset is frozen.
  std::vector<double> controller = distance(tr.act_xyz, tr.preset_xyz);
  if (s.planned_cycles && *s.planned_cycles >= 1 && *s.planned_cycles < controller.size()) {
    std::fill(controller.begin() + static_cast<std::ptrdiff_t>(*s.planned_cycles), controller.end(),
              NAN);
  }
  spec.series = {{"drive frame", kErrorColor, tr.t, distance(tr.act_xyz, tr.cmd_xyz)},
                 measured("controller frame", colors::orange, tr.t, controller),
                 {"load side", colors::brown, tr.t, distance(tr.load_xyz, tr.cmd_xyz)}};
  for (Series contour : {measured("contour, tool", colors::black, tr.t, tr.contour_mm),
                         measured("contour, preset", kPresetColor, tr.t, tr.preset_contour_mm)}) {
    if (!contour.x.empty()) {
      spec.series.push_back(std::move(contour));
    }
  }
  spec.events = run_markers(s);
  return spec;
}

}  // namespace

ReportSection write_tool_plots(PlotSink& sink, const RunTrajectory& tr, const RunInput& input,
                               const RunSummary& s) {
  ReportSection section{"Task space: the tool centre", {}};
  const XyzSignals initial = initial_path(input);
  section.images.push_back(sink.image(
      tool_path_views(sink.ctx, initial, tr), "tool_path",
      "Figs. 41-43: tool path initial (forward kinematics of the input), preset and actual, "
      "projected on the plane of its two largest extents and seen edge-on, both to scale"));

  PlotSpec error;
  error.title = "Tool centre error, actual - preset";
  error.x_label = "time [s]";
  error.y_label = "[mm]";
  std::vector<double> distance(tr.t.size());
  XyzSignals component;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double d = tr.act_xyz[k][i] - tr.cmd_xyz[k][i];
      component[k].push_back(d);
      sum += d * d;
    }
    distance[i] = std::sqrt(sum);
  }
  for (int k = 0; k < 3; ++k) {
    error.series.push_back(
        {std::string("e") + kAxisNames[k], palette_color(k), tr.t, component[k]});
  }
  error.series.push_back({"distance", colors::black, tr.t, distance});
  const ThresholdRow* limit = numeric_threshold(s, "max_cartesian_error_mm");
  if (limit != nullptr) {
    add_threshold(error, limit->limit, false, "mm");
  }
  error.events = run_markers(s);
  section.images.push_back(sink.plot(
      error, "cartesian_error",
      "Fig. 44: Cartesian error of the tool centre, per coordinate and as a distance" +
          std::string(limit != nullptr ? ", and the threshold max_cartesian_error_mm" : "")));
  if (!tr.preset_q[0].empty()) {
    section.images.push_back(sink.plot(
        frame_errors(tr, s), "frame_errors",
        "The tool centre's errors in every frame: actual against the drives' command (drive "
        "frame) and against the controller's preset of the same cycle (controller frame), the "
        "load side against the command, and the distances of the tool and of the preset from "
        "the intended path (contour); the controller frame and the preset's contour over the "
        "planned cycles"));
  }
  return section;
}

}  // namespace mrtsltp::report::detail
