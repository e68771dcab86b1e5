// The report of one run, rendered from the files `mrtsltp run` wrote (docs/run-output.md):
// OUTDIR/trajectory.csv, OUTDIR/input.csv and OUTDIR/summary.json in; OUTDIR/plots/*.png,
// OUTDIR/frames/*.png and OUTDIR/index.html out. The same function serves `mrtsltp run` (after the
// simulation) and `mrtsltp report RUN_DIR` (re-rendering), so the two reports cannot drift apart.
#pragma once

#include <stdexcept>
#include <string>

namespace mrtsltp::report {

// A run file is missing, unreadable or malformed, or the model it names cannot be loaded. The
// message starts "PATH:LINE:COLUMN: field 'NAME': " where those are known, e.g.
// "/runs/a/trajectory.csv:17:9: field 'cmd_q2': 'x' is not a number".
class RunReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunReportOptions {
  // Size of each frame; must fit the model's <visual><global offwidth offheight/> (1280x720 for
  // models/robot6.xml), the buffer that every plot panel shares too.
  int frame_width = 1280;
  int frame_height = 720;
  // Shadows make the robot's pose easier to read; without them a frame costs about half.
  bool shadows = true;
};

// Reads the three files, makes one off-screen rendering context for summary.json's "model"
// (relative paths are taken from the run directory), and writes into `run_dir`:
//   plots/*.png   the paper's figures 16-24 and 35-44 for this run (docs/report.md lists them),
//   frames/*.png  the robot at summary.json render.frame_times_s (default: 6 instants evenly over
//                 the run) with the preset and actual tool paths, and frames/contact_sheet.png,
//   index.html    verdict, thresholds, key figures, events and faults, then the images.
// Every file is written atomically. Throws RunReportError for bad input (before anything is
// written) and std::runtime_error if rendering fails.
void render_run_report(const std::string& run_dir, const RunReportOptions& options = {});

}  // namespace mrtsltp::report
