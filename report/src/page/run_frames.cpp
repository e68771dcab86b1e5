#include "run_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mrtsltp/report/render/contact_sheet.hpp"
#include "mrtsltp/report/render/frame_render.hpp"
#include "mrtsltp/report/render/png_writer.hpp"
#include "run_plots.hpp"

namespace mrtsltp::report::detail {

namespace {

using Point = std::array<double, 3>;

// The recorder's tool centre is in mm in the robot's base frame, which is MuJoCo's world frame
// in metres (docs/robot-model.md).
std::vector<Point> path_m(const XyzSignals& xyz, std::size_t rows) {
  std::vector<Point> points(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    points[i] = {1e-3 * xyz[0][i], 1e-3 * xyz[1][i], 1e-3 * xyz[2][i]};
  }
  return points;
}

// The trajectory rows to show: the sample nearest each requested time, the run's end for later
// times (a run cut short by a fault still gets all its frames).
std::vector<std::size_t> frame_rows(const std::vector<double>& t, const RunSummary& summary) {
  std::vector<double> times = summary.frame_times_s;
  if (times.empty()) {
    for (int k = 0; k < kDefaultFrameCount; ++k) {
      times.push_back(t.front() + (t.back() - t.front()) * k / (kDefaultFrameCount - 1));
    }
  }
  std::vector<std::size_t> rows;
  for (double time : times) {
    const auto it = std::lower_bound(t.begin(), t.end(), time);
    std::size_t row = it == t.end() ? t.size() - 1 : static_cast<std::size_t>(it - t.begin());
    if (row > 0 && time - t[row - 1] < t[row] - time) {
      --row;
    }
    rows.push_back(row);
  }
  return rows;
}

std::array<double, kAxes> actual_pose(const RunTrajectory& tr, std::size_t row) {
  std::array<double, kAxes> q{};
  for (int j = 0; j < kAxes; ++j) {
    q[j] = tr.act_q[j][row];
  }
  return q;
}

// One camera for every frame, so that they compare, aimed at the middle of what moves or is
// drawn (the bounding spheres of the robot's moving links at each shown pose, and the preset
// path; the fixed base and the floor may be cut off), from the path's side of the robot (its
// base is the world origin) so that the path is in front of the arm rather than behind it,
// turned by 35 degrees so that depth still reads, and just far enough back that everything fits
// both the vertical and the horizontal field of view.
FreeCamera frame_camera(RunModel& robot, const RunTrajectory& tr,
                        const std::vector<std::size_t>& rows, const std::vector<Point>& path,
                        double aspect) {
  struct Sphere {
    Point c;
    double r;
  };
  std::vector<Sphere> spheres;
  const mjModel* m = robot.model();
  for (std::size_t row : rows) {
    robot.pose(actual_pose(tr, row));
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != 0) {
        const double* x = robot.data()->geom_xpos + 3 * g;
        spheres.push_back({{x[0], x[1], x[2]}, m->geom_rbound[g]});
      }
    }
  }
  for (const Point& p : path) {
    spheres.push_back({p, 0.0});
  }
  Point lo{INFINITY, INFINITY, INFINITY};
  Point hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Sphere& s : spheres) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], s.c[k] - s.r);
      hi[k] = std::max(hi[k], s.c[k] + s.r);
    }
  }
  FreeCamera cam;
  const Point at{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  cam.lookat = at;
  double cx = 0.0;
  double cy = 0.0;
  for (const Point& p : path) {
    cx += p[0];
    cy += p[1];
  }
  cam.azimuth = std::atan2(cy, cx) * 180.0 / M_PI + 180.0 + 35.0;

  // MuJoCo's free camera looks along `forward` from lookat - distance * forward.
  const double az = cam.azimuth * M_PI / 180.0;
  const double el = cam.elevation * M_PI / 180.0;
  const Point forward{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const Point right{std::sin(az), -std::cos(az), 0.0};
  const Point up{right[1] * forward[2] - right[2] * forward[1],
                 right[2] * forward[0] - right[0] * forward[2],
                 right[0] * forward[1] - right[1] * forward[0]};
  const double tan_v = std::tan(0.5 * m->vis.global.fovy * M_PI / 180.0);
  const double tan_h = aspect * tan_v;
  auto dot = [](const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  double distance = 0.3;
  for (const Sphere& s : spheres) {
    const Point d{s.c[0] - at[0], s.c[1] - at[1], s.c[2] - at[2]};
    const double depth = dot(d, forward);  // beyond lookat: further from the camera
    distance = std::max({distance, (std::abs(dot(d, right)) + s.r) / tan_h - depth + s.r,
                         (std::abs(dot(d, up)) + s.r) / tan_v - depth + s.r});
  }
  cam.distance = 1.05 * distance;  // a small margin round the edges
  return cam;
}

std::string time_label(double t) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "t = %.3f s", t);
  return buf;
}

}  // namespace

ReportSection write_run_frames(OffscreenContext& ctx, RunModel& robot, const RunTrajectory& tr,
                               const RunSummary& summary, const RunReportOptions& options,
                               const std::string& run_dir) {
  const std::vector<std::size_t> rows = frame_rows(tr.t, summary);
  const std::vector<Point> preset = path_m(tr.cmd_xyz, tr.t.size());
  const std::vector<Point> actual = path_m(tr.act_xyz, tr.t.size());

  FrameSpec spec;
  spec.camera = frame_camera(robot, tr, rows, preset,
                             static_cast<double>(options.frame_width) / options.frame_height);
  spec.shadows = options.shadows;
  ReportSection section{"Frames: the robot in its actual pose", {}};
  std::vector<Image> tiles;
  std::string instants;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t row = rows[k];
    robot.pose(actual_pose(tr, row));
    // The actual path encloses the preset one where they coincide (see FrameSpec): radius 6 mm
    // around 4 mm.
    spec.paths = {{"preset tool path", kPresetColor, preset, 0.004}};
    if (row >= 1) {
      spec.paths.push_back({"actual tool path so far", kActualColor,
                            std::vector<Point>(actual.begin(), actual.begin() + row + 1), 0.006});
    }
    spec.label = time_label(tr.t[row]);
    tiles.push_back(render_frame(ctx, robot.model(), robot.data(), spec, options.frame_width,
                                 options.frame_height));
    char name[64];
    std::snprintf(name, sizeof(name), "frames/frame_%02zu.png", k + 1);
    write_png(run_dir + "/" + name, tiles.back());
    section.images.push_back({name, "The robot at " + spec.label + " (actual joint positions)"});
    instants += (k == 0 ? "" : ", ") + short_number(tr.t[row]);
  }
  // Three across, each half size: the sheet is as wide as one frame and a half and reads at a
  // glance on the page.
  const std::string sheet = "frames/contact_sheet.png";
  const int columns = std::min<int>(3, static_cast<int>(tiles.size()));
  write_contact_sheet(tiles, columns, run_dir + "/" + sheet, 2);
  section.images.insert(section.images.begin(),
                        ReportImage{sheet, "Contact sheet: the robot at t = " + instants + " s"});
  return section;
}

}  // namespace mrtsltp::report::detail
