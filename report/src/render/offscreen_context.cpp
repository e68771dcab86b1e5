#include "mrtsltp/report/render/offscreen_context.hpp"

#include <GL/osmesa.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "mujoco_error_trap.hpp"

namespace mrtsltp::report {

namespace {

// OSMesa needs some colour buffer to make a context current; MuJoCo then renders into its own
// framebuffer object, so this one only has to exist.
constexpr int kOsmesaBufferSize = 16;

std::string describe_size(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// mj_loadXML reads files only; a one-file virtual file system keeps the built-in model in memory.
mjModel* load_plot_model(int width, int height) {
  const std::string xml = "<mujoco model=\"report_plots\"><visual><global offwidth=\"" +
                          std::to_string(width) + "\" offheight=\"" + std::to_string(height) +
                          "\"/></visual><worldbody/></mujoco>";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "report_plots.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("cannot create the built-in plot model in MuJoCo's VFS");
  }
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (model == nullptr) {
    throw std::runtime_error(std::string("cannot load the built-in plot model: ") + error);
  }
  return model;
}

}  // namespace

struct OffscreenContext::Impl {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> osmesa_buffer = std::vector<unsigned char>(
      static_cast<std::size_t>(kOsmesaBufferSize) * kOsmesaBufferSize * 4);
  mjrContext con{};
  const mjModel* model = nullptr;
  mjModel* owned_model = nullptr;  // the built-in plot model, if this context made it

  Impl() { mjr_defaultContext(&con); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  ~Impl() {
    if (osmesa != nullptr) {
      // mjr_freeContext deletes GL objects, which needs this context current.
      make_osmesa_current();
      mjr_freeContext(&con);
      OSMesaDestroyContext(osmesa);
    }
    if (owned_model != nullptr) {
      mj_deleteModel(owned_model);
    }
  }

  bool make_osmesa_current() {
    return OSMesaMakeCurrent(osmesa, osmesa_buffer.data(), GL_UNSIGNED_BYTE, kOsmesaBufferSize,
                             kOsmesaBufferSize) != 0;
  }

  void create(const mjModel* m, int fontscale) {
    if (m == nullptr) {
      throw std::invalid_argument("OffscreenContext: model is null");
    }
    model = m;
    osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (osmesa == nullptr) {
      throw std::runtime_error("OSMesaCreateContextExt(RGBA, depth 24, stencil 8) failed");
    }
    if (!make_osmesa_current()) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    try {
      detail::MujocoErrorTrap trap;
      mjr_makeContext(m, &con, fontscale);
      mjr_setBuffer(mjFB_OFFSCREEN, &con);
    } catch (const detail::MujocoError& e) {
      // The destructor frees whatever mjr_makeContext allocated before failing.
      throw std::runtime_error(std::string("mjr_makeContext failed: ") + e.what());
    }
    if (con.currentBuffer != mjFB_OFFSCREEN) {
      throw std::runtime_error(
          "MuJoCo has no offscreen framebuffer (con.currentBuffer != mjFB_OFFSCREEN); is "
          "libEGL loaded into the process? See docs/mujoco-osmesa.md");
    }
  }
};

OffscreenContext::OffscreenContext(const mjModel* model, int fontscale)
    : impl_(std::make_unique<Impl>()) {
  impl_->create(model, fontscale);
}

OffscreenContext::OffscreenContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

OffscreenContext OffscreenContext::for_plots(int max_width, int max_height, int fontscale) {
  if (max_width <= 0 || max_height <= 0) {
    throw std::invalid_argument("OffscreenContext::for_plots: size must be positive, got " +
                                describe_size(max_width, max_height));
  }
  auto impl = std::make_unique<Impl>();
  impl->owned_model = load_plot_model(max_width, max_height);
  impl->create(impl->owned_model, fontscale);
  return OffscreenContext(std::move(impl));
}

OffscreenContext::OffscreenContext(OffscreenContext&&) noexcept = default;
OffscreenContext& OffscreenContext::operator=(OffscreenContext&&) noexcept = default;
OffscreenContext::~OffscreenContext() = default;

void OffscreenContext::make_current() {
  if (!impl_->make_osmesa_current()) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->con);
}

const mjModel* OffscreenContext::model() const { return impl_->model; }
mjrContext& OffscreenContext::mujoco() { return impl_->con; }
int OffscreenContext::buffer_width() const { return impl_->con.offWidth; }
int OffscreenContext::buffer_height() const { return impl_->con.offHeight; }

void OffscreenContext::require_fits(int width, int height, const char* what) const {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument(std::string(what) + ": size must be positive, got " +
                                describe_size(width, height));
  }
  if (width > buffer_width() || height > buffer_height()) {
    throw std::invalid_argument(std::string(what) + ": " + describe_size(width, height) +
                                " exceeds the offscreen buffer " +
                                describe_size(buffer_width(), buffer_height()) +
                                "; raise <visual><global offwidth offheight/> in the model");
  }
}

Image OffscreenContext::read_pixels(int width, int height) {
  require_fits(width, height, "read_pixels");
  std::vector<unsigned char> bottom_up(static_cast<std::size_t>(width) * height * 3);
  mjr_readPixels(bottom_up.data(), nullptr, mjrRect{0, 0, width, height}, &impl_->con);
  Image image(width, height);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::memcpy(&image.rgb[y * row_bytes], &bottom_up[(height - 1 - y) * row_bytes], row_bytes);
  }
  return image;
}

}  // namespace mrtsltp::report
