#include "mrtsltp/report/render/figure_plot.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "gl_draw.hpp"
#include "mrtsltp/report/render/decimate.hpp"
#include "mrtsltp/report/render/png_writer.hpp"
#include "plot_axes.hpp"
#include "plot_labels.hpp"

namespace mrtsltp::report {

namespace {

using detail::ascii_for_gl;
using detail::LegendEntry;
using detail::LineStyle;
using detail::text_width;

constexpr Color kGrid{0.86F, 0.86F, 0.86F};
constexpr Color kLabelBox{1.0F, 1.0F, 1.0F, 0.85F};

std::string plot_name(const PlotSpec& spec) { return "plot '" + spec.title + "'"; }

// Empty if v can be drawn, else why not. mjvFigure stores float, so a finite double beyond
// FLT_MAX would become inf there.
std::string undrawable(double v) {
  if (!std::isfinite(v)) {
    return "a non-finite value";
  }
  return std::abs(v) > FLT_MAX ? "a value beyond float range" : "";
}

void validate(const PlotSpec& spec) {
  if (spec.series.empty()) {
    throw std::invalid_argument(plot_name(spec) + ": no series to draw");
  }
  if (spec.series.size() > mjMAXLINE) {
    throw std::invalid_argument(plot_name(spec) + ": " + std::to_string(spec.series.size()) +
                                " series, MuJoCo's figures draw at most " +
                                std::to_string(mjMAXLINE));
  }
  for (const Series& s : spec.series) {
    const std::string who = plot_name(spec) + ": series '" + s.name + "'";
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument(who + " has " + std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
    }
    if (s.y.empty()) {
      throw std::invalid_argument(who + " is empty");
    }
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      const std::string why = undrawable(undrawable(s.x[i]).empty() ? s.y[i] : s.x[i]);
      if (!why.empty()) {
        throw std::invalid_argument(who + " has " + why + " at index " + std::to_string(i) +
                                    " (x = " + std::to_string(s.x[i]) +
                                    ", y = " + std::to_string(s.y[i]) + ")");
      }
    }
  }
  for (const LimitLine& l : spec.limits) {
    if (!undrawable(l.y).empty()) {
      throw std::invalid_argument(plot_name(spec) + ": limit line '" + l.label + "' has " +
                                  undrawable(l.y));
    }
  }
  for (const EventMarker& e : spec.events) {
    if (!undrawable(e.x).empty()) {
      throw std::invalid_argument(plot_name(spec) + ": event '" + e.label + "' has " +
                                  undrawable(e.x));
    }
  }
}

struct DataRange {
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
};

// Limits and events widen the range so that every line asked for is visible.
DataRange data_range(const PlotSpec& spec) {
  DataRange r;
  for (const Series& s : spec.series) {
    const auto [x_lo, x_hi] = std::minmax_element(s.x.begin(), s.x.end());
    const auto [y_lo, y_hi] = std::minmax_element(s.y.begin(), s.y.end());
    r.x_min = std::min(r.x_min, *x_lo);
    r.x_max = std::max(r.x_max, *x_hi);
    r.y_min = std::min(r.y_min, *y_lo);
    r.y_max = std::max(r.y_max, *y_hi);
  }
  for (const LimitLine& l : spec.limits) {
    r.y_min = std::min(r.y_min, l.y);
    r.y_max = std::max(r.y_max, l.y);
  }
  for (const EventMarker& e : spec.events) {
    r.x_min = std::min(r.x_min, e.x);
    r.x_max = std::max(r.x_max, e.x);
  }
  return r;
}

// The plotting pane as mjr_figure laid it out, and the data-to-pixel map it used: its projection
// spans the axis range widened by 0.1% on each side.
struct Pane {
  int left, bottom, width, height;
  double x0, x1, y0, y1;

  int right() const { return left + width - 1; }
  int top() const { return bottom + height - 1; }
  int px(double x) const {
    const double pad = 0.001 * (x1 - x0);
    return left + static_cast<int>(std::lround((x - (x0 - pad)) / (x1 - x0 + 2 * pad) * width));
  }
  int py(double y) const {
    const double pad = 0.001 * (y1 - y0);
    return bottom + static_cast<int>(std::lround((y - (y0 - pad)) / (y1 - y0 + 2 * pad) * height));
  }
};

Pane pane_of(const mjvFigure& fig) {
  return Pane{fig.xaxispixel[0],
              fig.yaxispixel[0],
              fig.xaxispixel[1] - fig.xaxispixel[0] + 1,
              fig.yaxispixel[1] - fig.yaxispixel[0] + 1,
              fig.xaxisdata[0],
              fig.xaxisdata[1],
              fig.yaxisdata[0],
              fig.yaxisdata[1]};
}

struct Axes {
  detail::AxisTicks x, y;
};

// A limit line at the edge of the data gets a label's height of room beyond it, so that its
// label can sit outside the band the data occupies. The pane's height is estimated as the
// figure's less title, tick labels and x label (about four text rows).
DataRange with_label_room(const PlotSpec& spec, DataRange r, int char_height, int height) {
  if (spec.limits.empty()) {
    return r;
  }
  double data_lo = INFINITY, data_hi = -INFINITY;
  for (const Series& s : spec.series) {
    const auto [lo, hi] = std::minmax_element(s.y.begin(), s.y.end());
    data_lo = std::min(data_lo, *lo);
    data_hi = std::max(data_hi, *hi);
  }
  const int pane_h = std::max(1, height - 4 * char_height);
  const double f = std::min(0.2, 1.6 * char_height / pane_h);
  const double room = f * (r.y_max - r.y_min) / (1.0 - 2.0 * f);
  const bool limit_on_top = r.y_max > data_hi;
  const bool limit_at_bottom = r.y_min < data_lo;
  if (limit_on_top) {
    r.y_max += room;
  }
  if (limit_at_bottom) {
    r.y_min -= room;
  }
  return r;
}

// About one x tick per 4 text heights of width and one y tick per 3 of height. With equal aspect
// both axes share one round step, so that equal pixel spacing of the grid means equal units.
Axes choose_axes(const PlotSpec& spec, const mjrContext& con, int fig_width, int height) {
  const int ch = std::max(1, con.charHeight);
  const DataRange r = with_label_room(spec, data_range(spec), ch, height);
  if (!spec.equal_aspect) {
    // A time axis runs edge to edge; values get a margin so curves do not run along the frame.
    return {detail::nice_axis(r.x_min, r.x_max, std::clamp(fig_width / (4 * ch), 2, 10), 0.0),
            detail::nice_axis(r.y_min, r.y_max, std::clamp(height / (3 * ch), 2, 8), 0.04)};
  }
  // The pane will shrink along one axis to the data's ratio (it is estimated as the figure less
  // tick labels, title and x label). Start from a step that gives each axis about one label per
  // 4 (x) or 3 (y) text heights of its length, then refine while the labels still fit: a finer
  // step also rounds the range out less, which lets the pane grow, so the first guess is often
  // coarser than it needs to be.
  const int pane_w = std::max(1, fig_width - 6 * ch);
  const int pane_h = std::max(1, height - 4 * ch);
  auto both = [&](double step) {
    return Axes{detail::axis_with_step(r.x_min, r.x_max, step, 0.04),
                detail::axis_with_step(r.y_min, r.y_max, step, 0.04)};
  };
  auto labels_fit = [&](const Axes& a) {
    const double span_x = a.x.hi - a.x.lo;
    const double span_y = a.y.hi - a.y.lo;
    const double px_per_unit = std::min(pane_w / span_x, pane_h / span_y);
    return (a.x.count - 1) * 2.5 * ch <= span_x * px_per_unit &&
           (a.y.count - 1) * 1.5 * ch <= span_y * px_per_unit;
  };
  const double span_x = std::max(r.x_max - r.x_min, 1e-9);
  const double span_y = std::max(r.y_max - r.y_min, 1e-9);
  const double px_per_unit = std::min(pane_w / span_x, pane_h / span_y);
  const int x_ticks = std::clamp(static_cast<int>(span_x * px_per_unit / (4 * ch)), 1, 10);
  const int y_ticks = std::clamp(static_cast<int>(span_y * px_per_unit / (3 * ch)), 1, 8);
  Axes a = both(std::max(detail::nice_axis(r.x_min, r.x_max, x_ticks, 0.04).step,
                         detail::nice_axis(r.y_min, r.y_max, y_ticks, 0.04).step));
  for (int i = 0; i < 3; ++i) {
    const Axes finer = both(detail::finer_step(std::max(a.x.step, a.y.step)));
    if (!labels_fit(finer)) {
      break;
    }
    a = finer;
  }
  // axis_with_step coarsens an axis that would need more than 20 grid lines; both then take that
  // step.
  while (a.x.step != a.y.step) {
    a = both(std::max(a.x.step, a.y.step));
  }
  return a;
}

// Less than a pixel's deviation is invisible, and dropping those points keeps flat runs solid.
constexpr double kSimplifyTolerancePx = 0.25;

// `size` is the figure's pixel size, which bounds the pane's, so the simplification it scales
// is, if anything, finer than needed.
void fill_figure(mjvFigure* fig, const PlotSpec& spec, const std::string& title, const Axes& axes,
                 const mjrContext& con, mjrRect size) {
  mjv_defaultFigure(fig);
  fig->flg_legend = 0;  // MuJoCo's legend is hard to read on white; draw_legend replaces it
  fig->flg_ticklabel[0] = 1;
  fig->flg_ticklabel[1] = 1;
  fig->flg_extend = 0;
  fig->linewidth = static_cast<float>(detail::line_thickness(con));
  fig->gridwidth = 1.0F;
  const float white[4] = {1, 1, 1, 1};
  std::copy(white, white + 4, fig->figurergba);
  std::copy(white, white + 4, fig->panergba);
  fig->gridrgb[0] = kGrid.r;
  fig->gridrgb[1] = kGrid.g;
  fig->gridrgb[2] = kGrid.b;
  fig->textrgb[0] = fig->textrgb[1] = fig->textrgb[2] = 0.0F;
  detail::copy_to_fixed_buffer(fig->title, sizeof(fig->title), title);
  detail::copy_to_fixed_buffer(fig->xlabel, sizeof(fig->xlabel), ascii_for_gl(spec.x_label));
  for (auto& name : fig->linename) {
    detail::copy_to_fixed_buffer(name, sizeof(name), "");
  }

  fig->range[0][0] = static_cast<float>(axes.x.lo);
  fig->range[0][1] = static_cast<float>(axes.x.hi);
  fig->range[1][0] = static_cast<float>(axes.y.lo);
  fig->range[1][1] = static_cast<float>(axes.y.hi);
  fig->gridsize[0] = axes.x.count;
  fig->gridsize[1] = axes.y.count;
  detail::copy_to_fixed_buffer(fig->xformat, sizeof(fig->xformat), axes.x.format);
  detail::copy_to_fixed_buffer(fig->yformat, sizeof(fig->yformat), axes.y.format);

  // mjr_figure draws line 0 last, on top: the last series goes there.
  const std::size_t count = spec.series.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Series& s = spec.series[i];
    const std::size_t n = count - 1 - i;
    const std::vector<std::size_t> keep = simplify_in_pixels(
        s.x, s.y, decimate_min_max(s.y, mjMAXLINEPNT), size.width / (axes.x.hi - axes.x.lo),
        size.height / (axes.y.hi - axes.y.lo), kSimplifyTolerancePx);
    fig->linepnt[n] = static_cast<int>(keep.size());
    for (std::size_t k = 0; k < keep.size(); ++k) {
      fig->linedata[n][2 * k] = static_cast<float>(s.x[keep[k]]);
      fig->linedata[n][2 * k + 1] = static_cast<float>(s.y[keep[k]]);
    }
    fig->linergb[n][0] = s.color.r;
    fig->linergb[n][1] = s.color.g;
    fig->linergb[n][2] = s.color.b;
  }
}

// For equal aspect: the figure rectangle whose pane has the axes' width-to-height ratio, found from
// a first render (tick labels and title take the same room whatever the rectangle's size).
mjrRect equal_aspect_rect(const mjvFigure& fig, const Axes& axes, mjrRect first) {
  const Pane pane = pane_of(fig);
  const double ratio = (axes.x.hi - axes.x.lo) / (axes.y.hi - axes.y.lo);
  const int extra_w = first.width - pane.width;
  const int extra_h = first.height - pane.height;
  if (pane.width > ratio * pane.height) {
    const int w = extra_w + static_cast<int>(std::lround(ratio * pane.height));
    return mjrRect{first.left + (first.width - w) / 2, first.bottom, w, first.height};
  }
  const int h = extra_h + static_cast<int>(std::lround(pane.width / ratio));
  return mjrRect{first.left, first.bottom + first.height - h, first.width, h};
}

using detail::Box;
using detail::Segment;

// What mjr_figure drew, in pixels: labels keep clear of it.
std::vector<Segment> drawn_lines(const mjvFigure& fig, const Pane& pane) {
  std::vector<Segment> lines;
  for (int n = 0; n < mjMAXLINE; ++n) {
    for (int i = 0; i + 1 < fig.linepnt[n]; ++i) {
      const float* a = &fig.linedata[n][2 * i];
      lines.push_back({static_cast<double>(pane.px(a[0])), static_cast<double>(pane.py(a[1])),
                       static_cast<double>(pane.px(a[2])), static_cast<double>(pane.py(a[3]))});
    }
  }
  return lines;
}

Box pane_box(const Pane& pane) { return {pane.left, pane.bottom, pane.width, pane.height}; }

void draw_limits(const mjrContext& con, const Pane& pane, const PlotSpec& spec,
                 const std::vector<Segment>& lines, std::vector<Box>* placed) {
  const int thickness = detail::line_thickness(con);
  const int pad = std::max(2, con.charHeight / 8);
  const int box_h = con.charHeight + 2 * pad;
  const double middle = 0.5 * (pane.y0 + pane.y1);
  for (const LimitLine& l : spec.limits) {
    const int y = pane.py(l.y);
    detail::draw_hline(pane.left, pane.right(), y, thickness, LineStyle::dashed, l.color);
    const std::string label = ascii_for_gl(l.label);
    if (label.empty()) {
      continue;
    }
    const int box_w = text_width(con, label) + 2 * pad;
    // At the right end of the line, else its left end, else its middle; on the side facing away
    // from the data first (above an upper limit, below a lower one), where choose_axes left room.
    const int above = y + thickness;
    const int below = y - thickness - box_h;
    const int outer = l.y >= middle ? above : below;
    const int inner = l.y >= middle ? below : above;
    std::vector<Box> candidates;
    const int right = pane.right() - box_w - pad;
    const int left = pane.left + pad;
    const int centre = pane.left + (pane.width - box_w) / 2;
    for (int x : {right, left, centre}) {
      candidates.push_back({x, outer, box_w, box_h});
      candidates.push_back({x, inner, box_w, box_h});
    }
    const Box box = detail::place_label(candidates, pane_box(pane), *placed, lines, pad);
    detail::draw_text_box(con, box.x, box.y, label, l.color, kLabelBox, pad);
    placed->push_back(box);
  }
}

void draw_events(const mjrContext& con, const Pane& pane, const PlotSpec& spec,
                 const std::vector<Segment>& lines, std::vector<Box>* placed) {
  const int thickness = detail::line_thickness(con);
  const int pad = std::max(2, con.charHeight / 8);
  const int box_h = con.charHeight + 2 * pad;
  for (const EventMarker& e : spec.events) {
    const int x = pane.px(e.x);
    detail::draw_vline(x, pane.bottom, pane.top(), thickness, LineStyle::dotted, e.color);
  }
  // Each label at its event, right of its line (plot_labels.hpp), in the highest row clear of the
  // other labels and of the data, so that events close in time stay readable.
  for (const EventMarker& e : spec.events) {
    const std::string label = ascii_for_gl(e.label);
    if (label.empty()) {
      continue;
    }
    const int x = pane.px(e.x);
    const int box_w = text_width(con, label) + 2 * pad;
    const Box box =
        detail::place_event_label(x, thickness, box_w, box_h, pane_box(pane), *placed, lines, pad);
    detail::draw_text_box(con, box.x, box.y, label, e.color, kLabelBox, pad);
    placed->push_back(box);
  }
}

Image render_panel(OffscreenContext& ctx, const PlotSpec& spec, int width, int height) {
  validate(spec);
  ctx.require_fits(width, height, plot_name(spec).c_str());
  ctx.make_current();
  const mjrContext& con = ctx.mujoco();
  const int margin = con.charHeight / 2;

  std::vector<LegendEntry> legend;
  for (const Series& s : spec.series) {
    std::string name = ascii_for_gl(s.name);
    if (!name.empty()) {
      legend.push_back({std::move(name), s.color, LineStyle::solid});
    }
  }
  const detail::LegendSize legend_size = detail::measure_legend(con, legend);
  LegendPlacement placement = legend.empty() ? LegendPlacement::none : spec.legend;
  if (placement == LegendPlacement::outside_right && legend_size.width + 2 * margin > width / 3) {
    placement = LegendPlacement::inside_top_right;  // long names: keep the plot wide enough
  }
  const int fig_width =
      placement == LegendPlacement::outside_right ? width - legend_size.width - 2 * margin : width;

  // mjvFigure has no y-axis label: it goes at the left of the title row when it clears the
  // centred title, otherwise (or with no title) into the title itself. Either way the title row is
  // there, so the decision cannot change the layout of the pane.
  const std::string title = ascii_for_gl(spec.title);
  const std::string y_label = ascii_for_gl(spec.y_label);
  auto apart = [&](const mjrRect& rect) {
    return !y_label.empty() && !title.empty() &&
           text_width(con, y_label) + 3 * margin <= rect.width / 2 - text_width(con, title) / 2;
  };
  auto figure_title = [&](const mjrRect& rect) {
    if (y_label.empty() || apart(rect)) {
      return title;
    }
    return title.empty() ? y_label : title + ", " + y_label;
  };

  const Axes axes = choose_axes(spec, con, fig_width, height);
  auto fig = std::make_unique<mjvFigure>();  // ~800 KB: too big for the stack
  mjrRect fig_rect{0, 0, fig_width, height};
  fill_figure(fig.get(), spec, figure_title(fig_rect), axes, con, fig_rect);
  detail::fill_rect(0, 0, width, height, colors::white);
  mjr_figure(fig_rect, fig.get(), &con);
  if (spec.equal_aspect) {
    fig_rect = equal_aspect_rect(*fig, axes, fig_rect);
    detail::copy_to_fixed_buffer(fig->title, sizeof(fig->title), figure_title(fig_rect));
    detail::fill_rect(0, 0, width, height, colors::white);
    mjr_figure(fig_rect, fig.get(), &con);
  }
  const Pane pane = pane_of(*fig);

  // The legend is drawn last, over everything, but placed first so that labels avoid it.
  const std::vector<Segment> lines = drawn_lines(*fig, pane);
  int legend_x = 0;
  int legend_top = 0;
  std::vector<Box> labels;
  if (placement == LegendPlacement::outside_right) {
    // Beside the figure; an equal-aspect figure may have been narrowed and centred, and the
    // legend follows it rather than stay at the far edge.
    legend_x =
        std::min(width - legend_size.width - margin, fig_rect.left + fig_rect.width + margin);
    legend_top = pane.top();
  } else if (placement != LegendPlacement::none) {
    const int w = legend_size.width;
    const int h = legend_size.height;
    const int left = pane.left + margin;
    const int right = pane.right() - w - margin;
    const int top = pane.top() - margin - h;
    const int bottom = pane.bottom + margin;
    std::vector<Box> corners{{right, top, w, h}};
    if (placement == LegendPlacement::inside_clear) {
      corners.insert(corners.end(),
                     {{left, top, w, h}, {right, bottom, w, h}, {left, bottom, w, h}});
    }
    const Box box = detail::place_label(corners, pane_box(pane), {}, lines, 0);
    legend_x = box.x;
    legend_top = box.y + h;
    labels.push_back(box);
  }
  draw_limits(con, pane, spec, lines, &labels);
  draw_events(con, pane, spec, lines, &labels);
  if (apart(fig_rect)) {
    // The title row of mjr_figure: charHeight/2 below the top edge.
    detail::draw_text(con, fig_rect.left + margin,
                      fig_rect.bottom + fig_rect.height - margin - con.charHeight, y_label,
                      colors::black);
  }
  if (placement != LegendPlacement::none) {
    detail::draw_legend(con, legend, legend_x, legend_top);
  }
  return ctx.read_pixels(width, height);
}

}  // namespace

Image render_plot(OffscreenContext& ctx, const PlotSpec& spec, int width, int height) {
  return render_panel(ctx, spec, width, height);
}

Image render_plot_grid(OffscreenContext& ctx, const std::vector<PlotSpec>& panels, int columns,
                       int width, int height) {
  if (panels.empty() || columns <= 0) {
    throw std::invalid_argument("plot grid: needs at least one panel and one column");
  }
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  const int cell_w = width / columns;
  const int cell_h = height / rows;
  // Each panel is rendered alone and copied in, so the grid may exceed the offscreen buffer.
  Image grid(width, height, colors::white);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int col = static_cast<int>(i) % columns;
    const int row = static_cast<int>(i) / columns;
    grid.blit(render_panel(ctx, panels[i], cell_w, cell_h), col * cell_w, row * cell_h);
  }
  return grid;
}

void write_plot(OffscreenContext& ctx, const PlotSpec& spec, const std::string& path, int width,
                int height) {
  write_png(path, render_plot(ctx, spec, width, height));
}

void write_plot_grid(OffscreenContext& ctx, const std::vector<PlotSpec>& panels, int columns,
                     const std::string& path, int width, int height) {
  write_png(path, render_plot_grid(ctx, panels, columns, width, height));
}

}  // namespace mrtsltp::report
