// The frames of a run's report: the robot in its actual pose at chosen instants, with the preset
// tool path and the actual one travelled so far, and a contact sheet of them all.
#pragma once

#include <string>

#include "files/run_data.hpp"
#include "mrtsltp/report/page/html_report.hpp"
#include "mrtsltp/report/page/run_report.hpp"
#include "mrtsltp/report/render/offscreen_context.hpp"
#include "run_model.hpp"

namespace mrtsltp::report::detail {

inline constexpr int kDefaultFrameCount = 6;

// Writes frames/frame_NN.png (one per instant) and frames/contact_sheet.png, returns them for the
// page. The instants are summary.json's render.frame_times_s, clamped to the run, or
// kDefaultFrameCount evenly from start to end.
ReportSection write_run_frames(OffscreenContext& ctx, RunModel& robot,
                               const RunTrajectory& trajectory, const RunSummary& summary,
                               const RunReportOptions& options, const std::string& run_dir);

}  // namespace mrtsltp::report::detail
