// Off-screen renders of a MuJoCo model in a given state, with 3-D paths (e.g. the preset and the
// actual tool path) drawn into the scene as thin tubes.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mrtsltp/report/render/image.hpp"
#include "mrtsltp/report/render/offscreen_context.hpp"

namespace mrtsltp::report {

// MuJoCo's free camera, orbiting `lookat`.
struct FreeCamera {
  double azimuth = 135.0;    // degrees about the vertical axis
  double elevation = -25.0;  // degrees; negative looks down
  double distance = 0.0;     // metres from lookat; <= 0: 1.5 x the model's extent
  std::optional<std::array<double, 3>> lookat;  // world frame; unset: the model's centre
};

// A path drawn as a chain of capsules. Where two paths coincide (the actual tool path follows the
// preset one within millimetres) give one a larger radius so that it visibly encloses the other,
// e.g. the actual path travelled so far around the whole preset path.
struct Polyline {
  std::string name;  // legend text; empty: not in the legend
  Color color;
  std::vector<std::array<double, 3>> points;  // world frame, model units (metres); >= 2 points
  double radius = 0.0;                        // tube radius; <= 0: 0.3% of the model's extent
};

struct FrameSpec {
  FreeCamera camera;
  std::vector<Polyline> paths;
  std::string label;         // drawn top-left, e.g. "t = 0.50 s"; empty: none
  bool legend = true;        // names of the paths, bottom-left
  bool shadows = true;       // with llvmpipe, 1280x720 costs ~25 ms without and ~60 ms with
  bool reflections = false;  // shadows and reflections
};

// Renders `model` in the state held by `data`: the caller sets qpos and runs mj_forward (or
// mj_kinematics and mj_camlight) first; nothing here changes the state. `model` must be the model
// `ctx` was made for (its meshes and textures live in the context). Paths longer than the scene's
// geom budget are simplified (Douglas-Peucker), never cut short. Throws std::invalid_argument for
// a different model, a path with fewer than 2 points or a non-finite point, or a size the buffer
// cannot hold; std::runtime_error if MuJoCo fails.
Image render_frame(OffscreenContext& ctx, const mjModel* model, mjData* data, const FrameSpec& spec,
                   int width, int height);

// render_frame, then write_png (atomic, fast zlib level).
void write_frame(OffscreenContext& ctx, const mjModel* model, mjData* data, const FrameSpec& spec,
                 const std::string& path, int width, int height);

}  // namespace mrtsltp::report
