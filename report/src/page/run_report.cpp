#include "mrtsltp/report/page/run_report.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

#include "files/run_data.hpp"
#include "run_frames.hpp"
#include "run_model.hpp"
#include "run_page.hpp"
#include "run_plots.hpp"

namespace mrtsltp::report {

void render_run_report(const std::string& run_dir, const RunReportOptions& options) {
  namespace fs = std::filesystem;
  // Everything that can be wrong with the input is found before the first file is written.
  const detail::RunSummary summary = detail::read_run_summary(run_dir + "/summary.json");
  const detail::RunTrajectory trajectory = detail::read_trajectory_csv(run_dir + "/trajectory.csv");
  const detail::RunInput input = detail::read_input_csv(run_dir + "/input.csv");
  detail::RunModel robot(summary.model);
  // The context's buffer is the model's; every image must fit it (see OffscreenContext).
  const int need_w = std::max(kDefaultPlotWidth, options.frame_width);
  const int need_h = std::max(kDefaultPlotHeight, options.frame_height);
  const mjVisual& vis = robot.model()->vis;
  if (vis.global.offwidth < need_w || vis.global.offheight < need_h) {
    throw RunReportError(summary.model + ": the offscreen buffer " +
                         std::to_string(vis.global.offwidth) + "x" +
                         std::to_string(vis.global.offheight) + " is smaller than the report's " +
                         std::to_string(need_w) + "x" + std::to_string(need_h) +
                         " images; raise <visual><global offwidth offheight/>");
  }
  for (const char* sub : {"plots", "frames"}) {
    std::error_code error;
    fs::create_directories(fs::path(run_dir) / sub, error);
    if (error) {
      throw RunReportError(run_dir + "/" + sub +
                           ": cannot create the directory: " + error.message());
    }
  }

  // One context for everything (making it costs 0.15-0.35 s): the robot's, whose offscreen buffer
  // every plot panel and frame must fit.
  OffscreenContext ctx(robot.model());
  detail::PlotSink plots{ctx, run_dir};
  std::vector<ReportSection> sections =
      detail::write_joint_plots(plots, trajectory, input, summary);
  sections.push_back(detail::write_tool_plots(plots, trajectory, input, summary));
  sections.push_back(detail::write_run_frames(ctx, robot, trajectory, summary, options, run_dir));
  write_html_report(run_dir + "/index.html", detail::run_page(summary, std::move(sections)));
}

}  // namespace mrtsltp::report
