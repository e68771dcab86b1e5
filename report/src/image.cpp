#include "mrtsltp/report/image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace mrtsltp::report {

Color paletteColor(std::size_t i) {
  static constexpr std::array<Color, 10> kPalette{
      colors::blue,  colors::orange, colors::green, colors::red,   colors::purple,
      colors::brown, colors::pink,   colors::grey,  colors::olive, colors::cyan};
  return kPalette[i % kPalette.size()];
}

namespace {
std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0F, 1.0F) * 255.0F));
}
}  // namespace

Image::Image(int w, int h, Color fill) : width(w), height(h) {
  if (w <= 0 || h <= 0) {
    throw std::invalid_argument("image size must be positive, got " + std::to_string(w) + "x" +
                                std::to_string(h));
  }
  const std::uint8_t px[3] = {toByte(fill.r), toByte(fill.g), toByte(fill.b)};
  rgb.assign(static_cast<std::size_t>(w) * h * 3, px[0]);
  if (px[1] != px[0] || px[2] != px[0]) {  // not grey: set the other channels too
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
      rgb[i + 1] = px[1];
      rgb[i + 2] = px[2];
    }
  }
}

void Image::blit(const Image& src, int x, int y) {
  const int x0 = std::max(0, x);
  const int x1 = std::min(width, x + src.width);
  if (x1 <= x0) {
    return;
  }
  for (int row = std::max(0, y); row < std::min(height, y + src.height); ++row) {
    std::memcpy(pixel(x0, row), src.pixel(x0 - x, row - y), static_cast<std::size_t>(x1 - x0) * 3);
  }
}

}  // namespace mrtsltp::report
