#include "mrtsltp/report/render/frame_render.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gl_draw.hpp"
#include "mrtsltp/report/render/decimate.hpp"
#include "mrtsltp/report/render/png_writer.hpp"
#include "mujoco_error_trap.hpp"

namespace mrtsltp::report {

namespace {

using Point = std::array<double, 3>;

// Room for the paths on top of the model's own geoms. Each tube segment is one geom, and with
// llvmpipe every geom costs about 0.16 ms to draw (twice that with shadows), whatever its size.
constexpr int kPathGeomBudget = 1000;

struct Scene {
  mjvScene scn;
  Scene(const mjModel* m, int maxgeom) {
    mjv_defaultScene(&scn);
    mjv_makeScene(m, &scn, maxgeom);
  }
  ~Scene() { mjv_freeScene(&scn); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
};

double distance(const Point& a, const Point& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double distance_to_segment(const Point& p, const Point& a, const Point& b) {
  const Point ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  double t = 0.0;
  if (len2 > 0.0) {
    t = ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1] + (p[2] - a[2]) * ab[2]) / len2;
    t = std::clamp(t, 0.0, 1.0);
  }
  return distance(p, Point{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]});
}

// Douglas-Peucker: a subset of the points whose polyline stays within `tolerance` of all of them.
// Straight runs become one tube segment and arcs a few dozen, which keeps geoms (and render time)
// low for a path of any sampling rate.
std::vector<Point> simplify(const std::vector<Point>& points, double tolerance) {
  const std::vector<bool> keep = douglas_peucker(
      points.size(), tolerance, [&](std::size_t i, std::size_t first, std::size_t last) {
        return distance_to_segment(points[i], points[first], points[last]);
      });
  std::vector<Point> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i] && (kept.empty() || distance(points[i], kept.back()) > 0.0)) {
      kept.push_back(points[i]);  // a zero-length segment has no direction for a connector
    }
  }
  return kept;
}

// Simplifies to within a quarter of the tube radius (invisible at tube scale), coarser if the
// path still needs more than `max_segments` tubes.
std::vector<Point> thin_path(const std::vector<Point>& points, double radius, int max_segments) {
  double tolerance = 0.25 * radius;
  std::vector<Point> kept = simplify(points, tolerance);
  while (static_cast<int>(kept.size()) - 1 > std::max(1, max_segments)) {
    tolerance *= 2.0;
    kept = simplify(points, tolerance);
  }
  return kept;
}

void validate(const OffscreenContext& ctx, const mjModel* model, const mjData* data,
              const FrameSpec& spec) {
  if (model == nullptr || data == nullptr) {
    throw std::invalid_argument("render_frame: model and data must not be null");
  }
  if (model != ctx.model()) {
    throw std::invalid_argument(
        "render_frame: the model is not the one the rendering context was made for");
  }
  for (const Polyline& p : spec.paths) {
    if (p.points.size() < 2) {
      throw std::invalid_argument("render_frame: path '" + p.name + "' has " +
                                  std::to_string(p.points.size()) + " points, needs at least 2");
    }
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const Point& q = p.points[i];
      if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2])) {
        throw std::invalid_argument("render_frame: path '" + p.name +
                                    "' has a non-finite point at index " + std::to_string(i));
      }
    }
  }
}

void add_paths(const mjModel* model, const FrameSpec& spec, mjvScene* scn) {
  std::size_t requested = 0;
  for (const Polyline& p : spec.paths) {
    requested += p.points.size() - 1;
  }
  const int free_geoms = scn->maxgeom - scn->ngeom;
  for (const Polyline& p : spec.paths) {
    const double radius = p.radius > 0.0 ? p.radius : 0.003 * model->stat.extent;
    // Each path gets a share of the free geoms in proportion to its length in points.
    const int share = static_cast<int>(static_cast<double>(free_geoms) *
                                       static_cast<double>(p.points.size() - 1) /
                                       static_cast<double>(std::max<std::size_t>(requested, 1)));
    const std::vector<Point> pts = thin_path(p.points, radius, share);
    const float rgba[4] = {p.color.r, p.color.g, p.color.b, p.color.a};
    for (std::size_t i = 0; i + 1 < pts.size() && scn->ngeom < scn->maxgeom; ++i) {
      mjvGeom* g = &scn->geoms[scn->ngeom];
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
      mjv_makeConnector(g, mjGEOM_CAPSULE, radius, pts[i][0], pts[i][1], pts[i][2], pts[i + 1][0],
                        pts[i + 1][1], pts[i + 1][2]);
      g->category = mjCAT_DECOR;
      g->objtype = mjOBJ_UNKNOWN;
      g->objid = -1;
      // Half self-lit, so the colour reads the same on the lit and the shaded side.
      g->emission = 0.3F;
      g->specular = 0.1F;
      ++scn->ngeom;
    }
  }
}

void set_camera(const mjModel* model, const FreeCamera& c, mjvCamera* cam) {
  mjv_defaultFreeCamera(model, cam);
  cam->azimuth = c.azimuth;
  cam->elevation = c.elevation;
  if (c.distance > 0.0) {
    cam->distance = c.distance;
  }
  if (c.lookat) {
    std::copy(c.lookat->begin(), c.lookat->end(), cam->lookat);
  }
}

}  // namespace

Image render_frame(OffscreenContext& ctx, const mjModel* model, mjData* data, const FrameSpec& spec,
                   int width, int height) {
  validate(ctx, model, data, spec);
  ctx.require_fits(width, height, "render_frame");
  ctx.make_current();
  const mjrContext& con = ctx.mujoco();
  // mjv_makeScene reports a failed allocation through mju_error, which would exit the process.
  const detail::MujocoErrorTrap trap;

  Scene scene(model, model->ngeom + model->nsite + model->njnt + kPathGeomBudget);
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvCamera cam;
  set_camera(model, spec.camera, &cam);
  mjv_updateScene(model, data, &opt, nullptr, &cam, mjCAT_ALL, &scene.scn);
  add_paths(model, spec, &scene.scn);
  scene.scn.flags[mjRND_SHADOW] = spec.shadows ? 1 : 0;
  scene.scn.flags[mjRND_REFLECTION] = spec.reflections ? 1 : 0;

  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &scene.scn, &con);

  const int margin = con.charHeight / 2;
  const std::string label = detail::ascii_for_gl(spec.label);
  if (!label.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label.c_str(), nullptr, &con);
  }
  if (spec.legend) {
    std::vector<detail::LegendEntry> entries;
    for (const Polyline& p : spec.paths) {
      std::string name = detail::ascii_for_gl(p.name);
      if (!name.empty()) {
        entries.push_back(
            {std::move(name), Color{p.color.r, p.color.g, p.color.b}, detail::LineStyle::solid});
      }
    }
    const detail::LegendSize size = detail::measure_legend(con, entries);
    detail::draw_legend(con, entries, margin, margin + size.height);
  }
  return ctx.read_pixels(width, height);
}

void write_frame(OffscreenContext& ctx, const mjModel* model, mjData* data, const FrameSpec& spec,
                 const std::string& path, int width, int height) {
  write_png(path, render_frame(ctx, model, data, spec, width, height));
}

}  // namespace mrtsltp::report
