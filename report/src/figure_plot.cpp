#include "mrtsltp/report/figure_plot.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "gl_draw.hpp"
#include "mrtsltp/report/decimate.hpp"
#include "mrtsltp/report/png_writer.hpp"
#include "plot_axes.hpp"

namespace mrtsltp::report {

namespace {

using detail::asciiForGl;
using detail::LegendEntry;
using detail::LineStyle;
using detail::textWidth;

constexpr Color kGrid{0.86F, 0.86F, 0.86F};
constexpr Color kLabelBox{1.0F, 1.0F, 1.0F, 0.85F};

std::string plotName(const PlotSpec& spec) { return "plot '" + spec.title + "'"; }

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
    throw std::invalid_argument(plotName(spec) + ": no series to draw");
  }
  if (spec.series.size() > mjMAXLINE) {
    throw std::invalid_argument(plotName(spec) + ": " + std::to_string(spec.series.size()) +
                                " series, MuJoCo's figures draw at most " +
                                std::to_string(mjMAXLINE));
  }
  for (const Series& s : spec.series) {
    const std::string who = plotName(spec) + ": series '" + s.name + "'";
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
      throw std::invalid_argument(plotName(spec) + ": limit line '" + l.label + "' has " +
                                  undrawable(l.y));
    }
  }
  for (const EventMarker& e : spec.events) {
    if (!undrawable(e.x).empty()) {
      throw std::invalid_argument(plotName(spec) + ": event '" + e.label + "' has " +
                                  undrawable(e.x));
    }
  }
}

struct DataRange {
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
};

// Limits and events widen the range so that every line asked for is visible.
DataRange dataRange(const PlotSpec& spec) {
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

Pane paneOf(const mjvFigure& fig) {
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

// About one x tick per 4 text heights of width and one y tick per 3 of height. With equal aspect
// both axes share one round step, so that equal pixel spacing of the grid means equal units.
Axes chooseAxes(const PlotSpec& spec, const mjrContext& con, int fig_width, int height) {
  const int ch = std::max(1, con.charHeight);
  const DataRange r = dataRange(spec);
  const double x_pad = spec.equal_aspect ? 0.04 : 0.0;  // a time axis runs edge to edge
  Axes a{detail::niceAxis(r.x_min, r.x_max, std::clamp(fig_width / (4 * ch), 2, 10), x_pad),
         detail::niceAxis(r.y_min, r.y_max, std::clamp(height / (3 * ch), 2, 8), 0.04)};
  if (!spec.equal_aspect) {
    return a;
  }
  // The finer step keeps the pane full; axisWithStep coarsens it if an axis would need more than
  // 20 grid lines, and then both take the coarser one.
  for (double step = std::min(a.x.step, a.y.step);; step = std::max(a.x.step, a.y.step)) {
    a.x = detail::axisWithStep(r.x_min, r.x_max, step, x_pad);
    a.y = detail::axisWithStep(r.y_min, r.y_max, step, 0.04);
    if (a.x.step == a.y.step) {
      return a;
    }
  }
}

void fillFigure(mjvFigure* fig, const PlotSpec& spec, const std::string& title, const Axes& axes,
                const mjrContext& con) {
  mjv_defaultFigure(fig);
  fig->flg_legend = 0;  // MuJoCo's legend is hard to read on white; drawLegend replaces it
  fig->flg_ticklabel[0] = 1;
  fig->flg_ticklabel[1] = 1;
  fig->flg_extend = 0;
  fig->linewidth = static_cast<float>(detail::lineThickness(con));
  fig->gridwidth = 1.0F;
  const float white[4] = {1, 1, 1, 1};
  std::copy(white, white + 4, fig->figurergba);
  std::copy(white, white + 4, fig->panergba);
  fig->gridrgb[0] = kGrid.r;
  fig->gridrgb[1] = kGrid.g;
  fig->gridrgb[2] = kGrid.b;
  fig->textrgb[0] = fig->textrgb[1] = fig->textrgb[2] = 0.0F;
  detail::copyToFixedBuffer(fig->title, sizeof(fig->title), title);
  detail::copyToFixedBuffer(fig->xlabel, sizeof(fig->xlabel), asciiForGl(spec.x_label));
  for (auto& name : fig->linename) {
    detail::copyToFixedBuffer(name, sizeof(name), "");
  }

  fig->range[0][0] = static_cast<float>(axes.x.lo);
  fig->range[0][1] = static_cast<float>(axes.x.hi);
  fig->range[1][0] = static_cast<float>(axes.y.lo);
  fig->range[1][1] = static_cast<float>(axes.y.hi);
  fig->gridsize[0] = axes.x.count;
  fig->gridsize[1] = axes.y.count;
  detail::copyToFixedBuffer(fig->xformat, sizeof(fig->xformat), axes.x.format);
  detail::copyToFixedBuffer(fig->yformat, sizeof(fig->yformat), axes.y.format);

  // mjr_figure draws line 0 last, on top: the last series goes there.
  const std::size_t count = spec.series.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Series& s = spec.series[i];
    const std::size_t n = count - 1 - i;
    const std::vector<std::size_t> keep = decimateMinMax(s.y, mjMAXLINEPNT);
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
mjrRect equalAspectRect(const mjvFigure& fig, const Axes& axes, mjrRect first) {
  const Pane pane = paneOf(fig);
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

// Pixel boxes already covered by a label, so later labels can avoid them.
struct Box {
  int x, y, w, h;
  bool overlaps(const Box& o, int gap) const {
    return x < o.x + o.w + gap && o.x < x + w + gap && y < o.y + o.h + gap && o.y < y + h + gap;
  }
};

void drawLimits(const mjrContext& con, const Pane& pane, const PlotSpec& spec,
                std::vector<Box>* placed) {
  const int thickness = detail::lineThickness(con);
  const int pad = std::max(2, con.charHeight / 8);
  const int box_h = con.charHeight + 2 * pad;
  for (const LimitLine& l : spec.limits) {
    const int y = pane.py(l.y);
    detail::drawHLine(pane.left, pane.right(), y, thickness, LineStyle::dashed, l.color);
    const std::string label = asciiForGl(l.label);
    if (label.empty()) {
      continue;
    }
    const int box_w = textWidth(con, label) + 2 * pad;
    // At the right end of the line, else at its left end, above the line, else below it: the
    // first place that leaves the pane's bounds and the other labels alone.
    const int above = y + thickness;
    const int below = y - thickness - box_h;
    const int right = pane.right() - box_w - pad;
    const int left = pane.left + pad;
    const Box candidates[] = {{right, above, box_w, box_h},
                              {right, below, box_w, box_h},
                              {left, above, box_w, box_h},
                              {left, below, box_w, box_h}};
    Box box = candidates[0];
    for (const Box& c : candidates) {
      const bool inside = c.y >= pane.bottom && c.y + c.h <= pane.top();
      if (inside && std::none_of(placed->begin(), placed->end(),
                                 [&](const Box& other) { return c.overlaps(other, pad); })) {
        box = c;
        break;
      }
    }
    detail::drawTextBox(con, box.x, box.y, label, l.color, kLabelBox, pad);
    placed->push_back(box);
  }
}

void drawEvents(const mjrContext& con, const Pane& pane, const PlotSpec& spec,
                std::vector<Box>* placed) {
  const int thickness = detail::lineThickness(con);
  const int pad = std::max(2, con.charHeight / 8);
  const int box_h = con.charHeight + 2 * pad;
  for (const EventMarker& e : spec.events) {
    const int x = pane.px(e.x);
    detail::drawVLine(x, pane.bottom, pane.top(), thickness, LineStyle::dotted, e.color);
  }
  // Labels beside their line, in the highest row that overlaps no other label, so events close
  // in time and limit labels near the top stay readable.
  for (const EventMarker& e : spec.events) {
    const std::string label = asciiForGl(e.label);
    if (label.empty()) {
      continue;
    }
    const int x = pane.px(e.x);
    const int box_w = textWidth(con, label) + 2 * pad;
    Box box{x + thickness + box_w <= pane.right() ? x + thickness : x - thickness - box_w,
            pane.top() - pad - box_h, box_w, box_h};
    while (box.y > pane.bottom &&
           std::any_of(placed->begin(), placed->end(),
                       [&](const Box& other) { return box.overlaps(other, pad); })) {
      box.y -= box_h + pad;
    }
    detail::drawTextBox(con, box.x, box.y, label, e.color, kLabelBox, pad);
    placed->push_back(box);
  }
}

Image renderPanel(OffscreenContext& ctx, const PlotSpec& spec, int width, int height) {
  validate(spec);
  ctx.requireFits(width, height, plotName(spec).c_str());
  ctx.makeCurrent();
  const mjrContext& con = ctx.mujoco();
  const int margin = con.charHeight / 2;

  std::vector<LegendEntry> legend;
  for (const Series& s : spec.series) {
    std::string name = asciiForGl(s.name);
    if (!name.empty()) {
      legend.push_back({std::move(name), s.color, LineStyle::solid});
    }
  }
  const detail::LegendSize legend_size = detail::measureLegend(con, legend);
  LegendPlacement placement = legend.empty() ? LegendPlacement::none : spec.legend;
  if (placement == LegendPlacement::outside_right && legend_size.width + 2 * margin > width / 3) {
    placement = LegendPlacement::inside_top_right;  // long names: keep the plot wide enough
  }
  const int fig_width =
      placement == LegendPlacement::outside_right ? width - legend_size.width - 2 * margin : width;

  // mjvFigure has no y-axis label: it goes at the left of the title row when it clears the
  // centred title, otherwise (or with no title) into the title itself. Either way the title row is
  // there, so the decision cannot change the layout of the pane.
  const std::string title = asciiForGl(spec.title);
  const std::string y_label = asciiForGl(spec.y_label);
  auto apart = [&](const mjrRect& rect) {
    return !y_label.empty() && !title.empty() &&
           textWidth(con, y_label) + 3 * margin <= rect.width / 2 - textWidth(con, title) / 2;
  };
  auto figureTitle = [&](const mjrRect& rect) {
    if (y_label.empty() || apart(rect)) {
      return title;
    }
    return title.empty() ? y_label : title + ", " + y_label;
  };

  const Axes axes = chooseAxes(spec, con, fig_width, height);
  auto fig = std::make_unique<mjvFigure>();  // ~800 KB: too big for the stack
  mjrRect fig_rect{0, 0, fig_width, height};
  fillFigure(fig.get(), spec, figureTitle(fig_rect), axes, con);
  detail::fillRect(0, 0, width, height, colors::white);
  mjr_figure(fig_rect, fig.get(), &con);
  if (spec.equal_aspect) {
    fig_rect = equalAspectRect(*fig, axes, fig_rect);
    detail::copyToFixedBuffer(fig->title, sizeof(fig->title), figureTitle(fig_rect));
    detail::fillRect(0, 0, width, height, colors::white);
    mjr_figure(fig_rect, fig.get(), &con);
  }
  const Pane pane = paneOf(*fig);

  // The legend is drawn last, over everything, but placed first so that labels avoid it.
  int legend_x = 0;
  int legend_top = 0;
  std::vector<Box> labels;
  if (placement == LegendPlacement::outside_right) {
    legend_x = width - legend_size.width - margin;
    legend_top = pane.top();
  } else if (placement == LegendPlacement::inside_top_right) {
    legend_x = pane.right() - legend_size.width - margin;
    legend_top = pane.top() - margin;
    labels.push_back(
        {legend_x, legend_top - legend_size.height, legend_size.width, legend_size.height});
  }
  drawLimits(con, pane, spec, &labels);
  drawEvents(con, pane, spec, &labels);
  if (apart(fig_rect)) {
    // The title row of mjr_figure: charHeight/2 below the top edge.
    detail::drawText(con, fig_rect.left + margin,
                     fig_rect.bottom + fig_rect.height - margin - con.charHeight, y_label,
                     colors::black);
  }
  if (placement != LegendPlacement::none) {
    detail::drawLegend(con, legend, legend_x, legend_top);
  }
  return ctx.readPixels(width, height);
}

}  // namespace

Image renderPlot(OffscreenContext& ctx, const PlotSpec& spec, int width, int height) {
  return renderPanel(ctx, spec, width, height);
}

Image renderPlotGrid(OffscreenContext& ctx, const std::vector<PlotSpec>& panels, int columns,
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
    grid.blit(renderPanel(ctx, panels[i], cell_w, cell_h), col * cell_w, row * cell_h);
  }
  return grid;
}

void writePlot(OffscreenContext& ctx, const PlotSpec& spec, const std::string& path, int width,
               int height) {
  writePng(path, renderPlot(ctx, spec, width, height));
}

void writePlotGrid(OffscreenContext& ctx, const std::vector<PlotSpec>& panels, int columns,
                   const std::string& path, int width, int height) {
  writePng(path, renderPlotGrid(ctx, panels, columns, width, height));
}

}  // namespace mrtsltp::report
