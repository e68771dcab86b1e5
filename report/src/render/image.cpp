#include "mrtsltp/report/render/image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace mrtsltp::report {

Color palette_color(std::size_t i) {
  static constexpr std::array<Color, 10> kPalette{
      colors::blue,  colors::orange, colors::green, colors::red,   colors::purple,
      colors::brown, colors::pink,   colors::grey,  colors::olive, colors::cyan};
  return kPalette[i % kPalette.size()];
}

namespace {
std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0F, 1.0F) * 255.0F));
}
}  // namespace

Image::Image(int w, int h, Color fill) : width(w), height(h) {
  if (w <= 0 || h <= 0) {
    throw std::invalid_argument("image size must be positive, got " + std::to_string(w) + "x" +
                                std::to_string(h));
  }
  const std::uint8_t px[3] = {to_byte(fill.r), to_byte(fill.g), to_byte(fill.b)};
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

Image trimmed(const Image& image, Color background, int margin) {
  const std::uint8_t bg[3] = {to_byte(background.r), to_byte(background.g), to_byte(background.b)};
  int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (std::memcmp(image.pixel(x, y), bg, 3) != 0) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  if (x1 < 0) {
    return image;
  }
  x0 = std::max(0, x0 - margin);
  y0 = std::max(0, y0 - margin);
  x1 = std::min(image.width - 1, x1 + margin);
  y1 = std::min(image.height - 1, y1 + margin);
  Image out(x1 - x0 + 1, y1 - y0 + 1, background);
  out.blit(image, -x0, -y0);
  return out;
}

}  // namespace mrtsltp::report
