// One off-screen OpenGL rendering context (OSMesa, software llvmpipe) with MuJoCo's renderer on
// top. Making it costs 0.15-0.35 s, so a report creates one and shares it between plots and frames.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "mrtsltp/report/render/image.hpp"

namespace mrtsltp::report {

class OffscreenContext {
 public:
  // Creates an OSMesa context (RGBA, 24-bit depth, 8-bit stencil), makes it current, then
  // mjr_makeContext for `model` (uploads its meshes and textures) and selects MuJoCo's offscreen
  // framebuffer. Its size is the model's <visual><global offwidth offheight/>; nothing larger can
  // be rendered. `model` must outlive the context. Throws std::runtime_error on any failure, with
  // everything created so far released (MuJoCo's errors are trapped instead of exiting).
  explicit OffscreenContext(const mjModel* model, int fontscale = mjFONTSCALE_200);

  // A context on a built-in empty model with a max_width x max_height offscreen buffer: all that
  // plots need when no robot model is at hand.
  static OffscreenContext for_plots(int max_width = 1920, int max_height = 1080,
                                    int fontscale = mjFONTSCALE_200);

  OffscreenContext(OffscreenContext&&) noexcept;
  OffscreenContext& operator=(OffscreenContext&&) noexcept;
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;
  ~OffscreenContext();

  // Binds this context and its offscreen buffer on the calling thread. Every render call does it,
  // so several contexts can coexist; a context must not be used by two threads at once.
  void make_current();

  const mjModel* model() const;
  mjrContext& mujoco();
  int buffer_width() const;
  int buffer_height() const;

  // Throws std::invalid_argument naming `what` when width x height does not fit the buffer
  // (MuJoCo would crop silently).
  void require_fits(int width, int height, const char* what) const;

  // Reads the width x height rectangle at the buffer's bottom-left corner and returns it top-down
  // (OpenGL rows are bottom-up).
  Image read_pixels(int width, int height);

 private:
  struct Impl;
  explicit OffscreenContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrtsltp::report
