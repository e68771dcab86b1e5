#include "mrtsltp/report/render/figure_plot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "report_test_support.hpp"

namespace mrtsltp::report {
namespace {

using test::count_near;
using test::near;
using test::plot_context;
using test::Region;
using ::testing::HasSubstr;

constexpr Color kA = colors::blue;
constexpr Color kB = colors::orange;
constexpr Color kEvent = colors::purple;

Series sampled(const std::string& name, Color c, int n, double (*f)(double)) {
  Series s{name, c, {}, {}};
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * i / (n - 1);
    s.x.push_back(t);
    s.y.push_back(f(t));
  }
  return s;
}

PlotSpec two_series() {
  PlotSpec spec;
  spec.title = "Joint 1 velocity";
  spec.x_label = "time [s]";
  spec.y_label = "velocity [rad/s]";
  spec.series = {sampled("upper", kA, 2001, [](double t) { return 2.0 + std::sin(3 * t); }),
                 sampled("lower", kB, 2001, [](double t) { return -2.0 + std::sin(3 * t); })};
  return spec;
}

// Rows (or columns) of `img` and the pixels near `c` in them.
struct Extent {
  int count = 0, x_min = 1 << 30, x_max = -1, y_min = 1 << 30, y_max = -1;
  double y_mean = 0;
};
Extent extent_of(const Image& img, Color c, Region r, int tol = 40) {
  Extent e;
  const auto match = near(c, tol);
  double sum = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (match(p[0], p[1], p[2])) {
        ++e.count;
        e.x_min = std::min(e.x_min, x);
        e.x_max = std::max(e.x_max, x);
        e.y_min = std::min(e.y_min, y);
        e.y_max = std::max(e.y_max, y);
        sum += y;
      }
    }
  }
  e.y_mean = e.count ? sum / e.count : 0;
  return e;
}

// The left 60% of the image: plot pane only, the outside legend is further right.
Region plot_area(const Image& img) { return {0, 0, img.width * 6 / 10, img.height}; }

TEST(FigurePlot, SeriesAreDrawnInTheirColoursWhereTheirValuesAre) {
  const Image img = render_plot(plot_context(), two_series());
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  const Extent a = extent_of(img, kA, plot_area(img));
  const Extent b = extent_of(img, kB, plot_area(img));
  EXPECT_GT(a.count, 1500) << "upper series barely drawn";
  EXPECT_GT(b.count, 1500) << "lower series barely drawn";
  EXPECT_LT(a.y_mean + 100, b.y_mean) << "the series with larger values must be higher";
  EXPECT_LT(a.y_max, b.y_min) << "the two bands (1..3 and -3..-1) must not overlap";
  // The background is white: most pixels are.
  EXPECT_GT(count_near(img, colors::white, test::whole(img), 3), img.width * img.height / 2);
}

TEST(FigurePlot, LegendShowsEverySeriesColourBesideThePlot) {
  const Image img = render_plot(plot_context(), two_series());
  const Region legend{img.width * 3 / 4, 0, img.width, img.height};
  EXPECT_GT(count_near(img, kA, legend), 100);
  EXPECT_GT(count_near(img, kB, legend), 100);
  // and black legend text next to the swatches
  EXPECT_GT(count_near(img, colors::black, legend, 60), 100);
}

TEST(FigurePlot, TitleAndAxisLabelsAreRendered) {
  PlotSpec spec = two_series();
  const Image with = render_plot(plot_context(), spec);
  spec.title.clear();
  spec.x_label.clear();
  spec.y_label.clear();
  const Image without = render_plot(plot_context(), spec);
  // The title row, right of the y tick labels.
  const Region top{with.width / 5, 0, with.width * 3 / 5, 50};
  EXPECT_GT(count_near(with, colors::black, top, 100), 200);
  EXPECT_EQ(count_near(without, colors::black, top, 100), 0);
}

TEST(FigurePlot, LimitLinesAreDashedAndEncloseTheData) {
  PlotSpec spec = two_series();
  spec.limits = {{"+Vmax 4 rad/s", 4.0}, {"-Vmax -4 rad/s", -4.0}};
  const Image img = render_plot(plot_context(), spec);
  const Region area = plot_area(img);
  const Extent a = extent_of(img, kA, area);
  const Extent b = extent_of(img, kB, area);

  // Rows where the limit colour spans much of the width are the limit lines.
  std::vector<int> rows;
  for (int y = 0; y < img.height; ++y) {
    if (count_near(img, colors::limit, {area.x0, y, area.x1, y + 1}) > area.x1 / 3) {
      rows.push_back(y);
    }
  }
  ASSERT_FALSE(rows.empty()) << "no limit line drawn";
  EXPECT_LT(rows.front(), a.y_min) << "+Vmax must lie above all data";
  EXPECT_GT(rows.back(), b.y_max) << "-Vmax must lie below all data";

  // Dashed: along the line the colour switches on and off many times.
  const int y = rows.front();
  const auto is_limit = near(colors::limit);
  int switches = 0;
  for (int x = area.x0 + 1; x < area.x1; ++x) {
    const std::uint8_t* p = img.pixel(x, y);
    const std::uint8_t* q = img.pixel(x - 1, y);
    switches += is_limit(p[0], p[1], p[2]) != is_limit(q[0], q[1], q[2]) ? 1 : 0;
  }
  EXPECT_GT(switches, 20);
}

TEST(FigurePlot, EventMarkersAreVerticalLinesAtTheirTimes) {
  PlotSpec spec = two_series();
  spec.events = {{"override 50%", 0.5, kEvent}, {"override 100%", 1.5, kEvent}};
  const Image img = render_plot(plot_context(), spec);
  // The lower series spans t = 0 .. 2 in the lower half, below the legend.
  const Extent a = extent_of(img, kB, {0, img.height / 2, img.width, img.height});
  std::vector<int> columns;
  for (int x = 0; x < img.width; ++x) {
    if (count_near(img, kEvent, {x, 0, x + 1, img.height}) > img.height / 6) {
      columns.push_back(x);
    }
  }
  ASSERT_FALSE(columns.empty()) << "no event marker drawn";
  const double expected_first = a.x_min + 0.25 * (a.x_max - a.x_min);
  const double expected_second = a.x_min + 0.75 * (a.x_max - a.x_min);
  EXPECT_NEAR(columns.front(), expected_first, 6);
  EXPECT_NEAR(columns.back(), expected_second, 6);
}

TEST(FigurePlot, DecimationKeepsAOneSampleSpikeOfALongSignal) {
  PlotSpec spec;
  spec.title = "spike";
  Series s{"signal", kA, {}, {}};
  const int n = 200'000;
  for (int i = 0; i < n; ++i) {
    s.x.push_back(i * 1e-3);
    s.y.push_back(i == n / 2 + 37 ? 10.0 : std::sin(i * 1e-3));  // off any regular stride
  }
  spec.series = {s};
  spec.limits = {{"", 1.0}};
  const Image img = render_plot(plot_context(), spec);
  int limit_row = -1;
  for (int y = 0; y < img.height && limit_row < 0; ++y) {
    if (count_near(img, colors::limit, {0, y, img.width * 6 / 10, y + 1}) > img.width / 5) {
      limit_row = y;
    }
  }
  ASSERT_GE(limit_row, 0);
  const Extent e = extent_of(img, kA, plot_area(img));
  // y = 10 is nine times as far from y = 1 as y = 1 is from 0: far above the limit line.
  EXPECT_LT(e.y_min, limit_row - 300) << "the spike was lost";
}

TEST(FigurePlot, GridHasEveryPanelDrawn) {
  std::vector<PlotSpec> panels;
  for (int j = 0; j < 6; ++j) {
    PlotSpec p = two_series();
    p.title = "Joint " + std::to_string(j + 1) + " velocity [rad/s]";
    p.legend = LegendPlacement::inside_top_right;
    panels.push_back(p);
  }
  const Image grid = render_plot_grid(plot_context(), panels, 3, 1920, 1080);
  ASSERT_EQ(grid.width, 1920);
  ASSERT_EQ(grid.height, 1080);
  for (int row = 0; row < 2; ++row) {
    for (int col = 0; col < 3; ++col) {
      const Region cell{col * 640, row * 540, col * 640 + 640, row * 540 + 540};
      EXPECT_GT(count_near(grid, kA, cell), 500) << "panel " << row << "," << col;
      EXPECT_GT(count_near(grid, kB, cell), 500) << "panel " << row << "," << col;
    }
  }
  // A 6x1 grid taller than the offscreen buffer still works: panels are rendered one by one.
  const Image tall = render_plot_grid(plot_context(), panels, 1, 1280, 6 * 300);
  for (int j = 0; j < 6; ++j) {
    EXPECT_GT(count_near(tall, kA, {0, j * 300, 1280, j * 300 + 300}), 500) << "panel " << j;
  }
}

TEST(FigurePlot, AShorterTitleLeavesNothingOfALongerOneBehind) {
  PlotSpec short_title = two_series();
  short_title.title = "q1";
  PlotSpec long_title = two_series();
  long_title.title = std::string(200, 'W');
  const Image first = render_plot(plot_context(), short_title);
  render_plot(plot_context(), long_title);
  const Image again = render_plot(plot_context(), short_title);
  EXPECT_EQ(first.rgb, again.rgb);
}

TEST(FigurePlot, NonAsciiTextIsRenderedWithoutReadingPastTheFontTables) {
  PlotSpec spec = two_series();
  spec.title = "Joint 1 \u00b1 limits, 90\u00b0 corner, \u00b5m error \u4e2d";
  spec.series[0].name = "preset \u2014 S-filtered";
  const Image img = render_plot(plot_context(), spec);
  EXPECT_GT(count_near(img, colors::black, {0, 0, img.width, 50}, 100), 200);
}

TEST(FigurePlot, LaterSeriesAreDrawnOnTop) {
  PlotSpec spec = two_series();
  spec.series[1].y = spec.series[0].y;  // identical curves: only the top one can show
  const Image img = render_plot(plot_context(), spec);
  EXPECT_GT(count_near(img, kB, plot_area(img), 30), 1500);
  EXPECT_LT(count_near(img, kA, plot_area(img), 30), 100);
}

TEST(FigurePlot, EqualAspectDrawsACircleRound) {
  PlotSpec spec;
  spec.title = "Tool path, top view";
  spec.x_label = "x [mm]";
  spec.y_label = "y [mm]";
  spec.equal_aspect = true;
  Series circle{"path", kA, {}, {}};
  for (int i = 0; i <= 720; ++i) {
    circle.x.push_back(400.0 + 100.0 * std::cos(i * M_PI / 360));
    circle.y.push_back(-50.0 + 100.0 * std::sin(i * M_PI / 360));
  }
  spec.series = {circle};
  const Image img = render_plot(plot_context(), spec);
  const Extent e = extent_of(img, kA, plot_area(img));
  ASSERT_GT(e.count, 500);
  EXPECT_NEAR(e.x_max - e.x_min, e.y_max - e.y_min, 4) << "the circle is drawn as an ellipse";
  EXPECT_GT(e.y_max - e.y_min, img.height / 3) << "the pane did not use the height";

  spec.equal_aspect = false;  // without it the 16:9 pane stretches the circle
  const Image stretched = render_plot(plot_context(), spec);
  const Extent s = extent_of(stretched, kA, plot_area(stretched));
  EXPECT_GT(s.x_max - s.x_min, 1.3 * (s.y_max - s.y_min));
}

TEST(FigurePlot, WritePlotWritesAPngOfTheRequestedSize) {
  test::ScratchDir dir;
  write_plot(plot_context(), two_series(), dir.file("p.png"), 800, 450);
  const Image back = test::read_png(dir.file("p.png"));
  EXPECT_EQ(back.width, 800);
  EXPECT_EQ(back.height, 450);
  EXPECT_GT(count_near(back, kA, test::whole(back)), 500);
}

void expect_invalid(const PlotSpec& spec, const std::string& fragment, int w = 1280, int h = 720) {
  try {
    render_plot(plot_context(), spec, w, h);
    ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(fragment));
  }
}

TEST(FigurePlot, BadInputIsRejectedWithAClearMessage) {
  PlotSpec none = two_series();
  none.series.clear();
  expect_invalid(none, "no series");

  PlotSpec empty = two_series();
  empty.series[1].x.clear();
  empty.series[1].y.clear();
  expect_invalid(empty, "series 'lower' is empty");

  PlotSpec mismatch = two_series();
  mismatch.series[0].y.pop_back();
  expect_invalid(mismatch, "series 'upper' has 2001 x values but 2000 y values");

  PlotSpec nan = two_series();
  nan.series[1].y[17] = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(nan, "series 'lower' has a non-finite value at index 17");

  PlotSpec inf = two_series();
  inf.series[0].x[3] = INFINITY;
  expect_invalid(inf, "non-finite value at index 3");

  PlotSpec huge = two_series();
  huge.series[0].y[4] = 1e300;  // finite, but not as a float
  expect_invalid(huge, "has a value beyond float range at index 4");

  PlotSpec bad_limit = two_series();
  bad_limit.limits = {{"+Vmax", std::numeric_limits<double>::quiet_NaN()}};
  expect_invalid(bad_limit, "limit line '+Vmax'");

  PlotSpec too_many = two_series();
  too_many.series.resize(101, too_many.series[0]);
  expect_invalid(too_many, "at most 100");

  expect_invalid(two_series(), "exceeds the offscreen buffer", 4000, 720);
  expect_invalid(two_series(), "size must be positive", 0, 720);
}

TEST(FigurePlot, ASingleSampleAndAConstantSignalStillPlot) {
  PlotSpec spec;
  spec.title = "constant";
  spec.series = {{"one", kA, {0.0}, {1.0}}, {"flat", kB, {0.0, 1.0, 2.0}, {3.0, 3.0, 3.0}}};
  const Image img = render_plot(plot_context(), spec);
  EXPECT_GT(extent_of(img, kB, plot_area(img)).count, 500);
}

// A legend inside the pane goes to the corner the data leaves clear: here the data fills the top
// half, so the legend must sit low, and stays clear of the lines.
TEST(FigurePlot, InsideClearLegendAvoidsTheData) {
  PlotSpec spec;
  spec.title = "legend placement";
  spec.series = {
      sampled("upper", kA, 500, [](double t) { return 2.0 + 0.2 * std::sin(9 * t); }),
      sampled("also upper", kB, 500, [](double t) { return 1.6 + 0.2 * std::cos(9 * t); })};
  spec.limits = {{"", -2.0, colors::limit}};  // an unlabelled line that leaves the lower half empty
  spec.legend = LegendPlacement::inside_clear;
  const Image img = render_plot(plot_context(), spec, 960, 480);
  const Region lower{0, img.height / 2, img.width, img.height};
  const Region upper{0, 40, img.width, img.height / 2};
  // The series' colours in the lower half can only be the legend's swatches.
  EXPECT_GT(count_near(img, kA, lower), 60);
  EXPECT_GT(count_near(img, kB, lower), 60);
  EXPECT_GT(count_near(img, kA, upper), 1000);  // the data itself
}

// Limit labels are placed where no line runs: above an upper limit, with room made for them.
TEST(FigurePlot, LimitLabelsKeepClearOfTheData) {
  PlotSpec spec;
  spec.title = "labels";
  spec.series = {sampled("v", kA, 2000, [](double t) { return 0.95 * std::sin(6 * t); })};
  spec.limits = {{"+Vmax 1 rad/s", 1.0, colors::limit}, {"-Vmax", -1.0, colors::limit}};
  spec.legend = LegendPlacement::none;
  const Image img = render_plot(plot_context(), spec, 960, 480);
  // Rows of the +Vmax line and of the label text (limit colour, away from the dashes).
  const Extent limit = extent_of(img, colors::limit, test::whole(img), 30);
  const Extent data = extent_of(img, kA, test::whole(img), 30);
  ASSERT_GT(limit.count, 500);
  // Some limit-coloured pixels (the label) lie above the topmost data row by a text height.
  EXPECT_LT(limit.y_min + 20, data.y_min);
}

}  // namespace
}  // namespace mrtsltp::report
