// The plots of a run's report (the paper's Figs. 16-24 and 35-44), written to OUTDIR/plots and
// returned as captioned page sections in the paper's order.
#pragma once

#include <string>
#include <vector>

#include "files/run_data.hpp"
#include "mrtsltp/report/page/html_report.hpp"
#include "mrtsltp/report/render/figure_plot.hpp"
#include "mrtsltp/report/render/offscreen_context.hpp"

namespace mrtsltp::report::detail {

// One colour per role, the same in every plot and in the frames (the robot is orange).
inline constexpr Color kInputColor = colors::purple;
inline constexpr Color kPresetColor = colors::blue;
inline constexpr Color kActualColor = colors::green;
inline constexpr Color kErrorColor = colors::red;

// Six joints as one image: two columns of three panels of 960x480, wide enough for a time axis
// and tall enough that limit and event labels (at the context's 200% font) leave the data clear.
inline constexpr int kJointGridColumns = 2;
inline constexpr int kJointGridWidth = 1920;
inline constexpr int kJointGridHeight = 1440;

// Where plots go and how they are named on the page.
struct PlotSink {
  OffscreenContext& ctx;
  std::string run_dir;

  // Write plots/NAME.png and return its entry for the page.
  ReportImage plot(const PlotSpec& spec, const std::string& name, const std::string& caption);
  ReportImage grid(const std::vector<PlotSpec>& panels, int columns, int width, int height,
                   const std::string& name, const std::string& caption);
  // An image composed by the caller.
  ReportImage image(const Image& image, const std::string& name, const std::string& caption);
};

// Velocity-tuning, stop and resume commands and faults as vertical markers at their times.
std::vector<EventMarker> run_markers(const RunSummary& summary);

// The threshold `name` of the summary when its limit is a number, else nullptr.
const ThresholdRow* numeric_threshold(const RunSummary& summary, const std::string& name);

// Three significant digits, for labels: "3.14", "0.0005", "1.2e+03".
std::string short_number(double v);

// An error plot's threshold: dashed lines at +limit (and -limit when `both_signs`) once the error
// reaches a quarter of it; further off, the lines would squash the data into a flat band, so the
// title names the threshold instead.
void add_threshold(PlotSpec& spec, double limit, bool both_signs, const std::string& unit);

// "+NAME v UNIT" and "-NAME" dashed lines at +-v.
std::vector<LimitLine> plus_minus(const std::string& name, double v, const std::string& unit);

// Input (Figs. 16-18), preset (19-24), preset vs actual (35-38), joint errors (39-40).
std::vector<ReportSection> write_joint_plots(PlotSink& sink, const RunTrajectory& trajectory,
                                             const RunInput& input, const RunSummary& summary);

// Tool paths initial / preset / actual (41-43) and the Cartesian error (44).
ReportSection write_tool_plots(PlotSink& sink, const RunTrajectory& trajectory,
                               const RunInput& input, const RunSummary& summary);

}  // namespace mrtsltp::report::detail
