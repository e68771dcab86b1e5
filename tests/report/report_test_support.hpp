// Helpers shared by the report tests: reading PNGs back, counting pixels of a colour, scratch
// directories, and rendering contexts made once per test binary (each costs 0.15-0.35 s).
#pragma once

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "mrtsltp/report/render/image.hpp"
#include "mrtsltp/report/render/offscreen_context.hpp"

namespace mrtsltp::report::test {

// Reads an 8-bit RGB PNG with libpng's simplified API (independent of the writer's code path).
inline Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    throw std::runtime_error("cannot read " + path + ": " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    throw std::runtime_error("cannot decode " + path + ": " + png.message);
  }
  return image;
}

struct Region {
  int x0, y0, x1, y1;  // half-open, image coordinates (y down)
};
inline Region whole(const Image& img) { return {0, 0, img.width, img.height}; }

inline int count_pixels(const Image& img, Region r,
                        const std::function<bool(int, int, int)>& pred) {
  int n = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      n += pred(p[0], p[1], p[2]) ? 1 : 0;
    }
  }
  return n;
}

// Pixels within `tol` (per channel, 0..255) of colour c.
inline std::function<bool(int, int, int)> near(Color c, int tol = 40) {
  const int r = static_cast<int>(c.r * 255.0F + 0.5F);
  const int g = static_cast<int>(c.g * 255.0F + 0.5F);
  const int b = static_cast<int>(c.b * 255.0F + 0.5F);
  return [=](int pr, int pg, int pb) {
    return std::abs(pr - r) <= tol && std::abs(pg - g) <= tol && std::abs(pb - b) <= tol;
  };
}

inline int count_near(const Image& img, Color c, Region r, int tol = 40) {
  return count_pixels(img, r, near(c, tol));
}

// A fresh, empty directory per call, removed by the destructor.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("mrtsltp_report_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// One plot context for the whole binary.
inline OffscreenContext& plot_context() {
  static OffscreenContext ctx = OffscreenContext::for_plots(1920, 1080);
  return ctx;
}

}  // namespace mrtsltp::report::test
