// Engineering line plots rendered off-screen with MuJoCo's mjvFigure: white style, round tick
// values, a hand-drawn legend, dashed horizontal limit lines and dotted vertical event markers.
#pragma once

#include <string>
#include <vector>

#include "mrtsltp/report/render/image.hpp"
#include "mrtsltp/report/render/offscreen_context.hpp"

namespace mrtsltp::report {

// Series are drawn in order, so a later one lies on top where they coincide (put "actual" after
// "preset" to see it).
struct Series {
  std::string name;  // legend text; may carry the unit, e.g. "actual q1 [rad]"
  Color color;
  std::vector<double> x;  // any length >= 1, same as y; long series are decimated keeping peaks
  std::vector<double> y;
};

// A horizontal line across the plot, e.g. +Vmax and -Vmax, drawn dashed and labelled at its
// right end.
struct LimitLine {
  std::string label;  // e.g. "+Vmax 3.14 rad/s"
  double y = 0.0;
  Color color = colors::limit;
};

// A vertical line at an instant, e.g. a velocity-tuning event, drawn dotted and labelled at the
// top of the plot.
struct EventMarker {
  std::string label;  // e.g. "override 50%"
  double x = 0.0;
  Color color = colors::grey;
};

enum class LegendPlacement {
  outside_right,     // beside the plot: never hides data (the default)
  inside_top_right,  // over the plot: leaves it all the width, for small panels
  inside_clear,      // over the plot, in the corner its lines leave clearest (top right on a tie)
  none,
};

struct PlotSpec {
  std::string title;           // e.g. "Joint 1 velocity, preset vs actual"
  std::string x_label;         // with unit, e.g. "time [s]"
  std::string y_label;         // with unit, e.g. "velocity [rad/s]"; shown beside the title
  std::vector<Series> series;  // 1 .. mjMAXLINE (100)
  std::vector<LimitLine> limits;
  std::vector<EventMarker> events;
  LegendPlacement legend = LegendPlacement::outside_right;
  // One data unit is as long on both axes (the pane shrinks to fit), for paths in a plane
  // (x [mm] against y [mm]) whose shape must not be distorted.
  bool equal_aspect = false;
};

inline constexpr int kDefaultPlotWidth = 1280;
inline constexpr int kDefaultPlotHeight = 720;

// Renders one plot. Throws std::invalid_argument, naming the plot and the series, for no series,
// an empty series, x and y of different lengths, a non-finite value or limit, more than 100
// series, or a size that does not fit the context's offscreen buffer. Text is rendered in ASCII
// (see the .cpp for the symbols that are transliterated).
Image render_plot(OffscreenContext& ctx, const PlotSpec& spec, int width = kDefaultPlotWidth,
                  int height = kDefaultPlotHeight);

// Several plots in one image, row-major in a grid of `columns` columns (e.g. six joints as 3x2 or
// 6x1); each cell is width/columns x height/rows and must fit the offscreen buffer, the whole
// image need not.
Image render_plot_grid(OffscreenContext& ctx, const std::vector<PlotSpec>& panels, int columns,
                       int width, int height);

// render_plot / render_plot_grid, then write_png (atomic, fast zlib level).
void write_plot(OffscreenContext& ctx, const PlotSpec& spec, const std::string& path,
                int width = kDefaultPlotWidth, int height = kDefaultPlotHeight);
void write_plot_grid(OffscreenContext& ctx, const std::vector<PlotSpec>& panels, int columns,
                     const std::string& path, int width, int height);

}  // namespace mrtsltp::report
