// Plain RGB images and colours shared by the plot, frame, contact-sheet and PNG code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrtsltp::report {

// Linear 0..1 components; alpha is used only where a renderer blends (path tubes, legend boxes).
struct Color {
  float r = 0.0F;
  float g = 0.0F;
  float b = 0.0F;
  float a = 1.0F;
};

// A qualitative palette that stays distinguishable on white (the "tab10" hues), so callers
// colouring six joints or preset/actual pairs need not invent colours.
namespace colors {
inline constexpr Color blue{0.122F, 0.467F, 0.706F};
inline constexpr Color orange{1.000F, 0.498F, 0.055F};
inline constexpr Color green{0.173F, 0.627F, 0.173F};
inline constexpr Color red{0.839F, 0.153F, 0.157F};
inline constexpr Color purple{0.580F, 0.404F, 0.741F};
inline constexpr Color brown{0.549F, 0.337F, 0.294F};
inline constexpr Color pink{0.890F, 0.467F, 0.761F};
inline constexpr Color grey{0.498F, 0.498F, 0.498F};
inline constexpr Color olive{0.737F, 0.741F, 0.133F};
inline constexpr Color cyan{0.090F, 0.745F, 0.812F};
inline constexpr Color black{0.0F, 0.0F, 0.0F};
inline constexpr Color white{1.0F, 1.0F, 1.0F};
// Limit lines: a dark red that differs from every palette hue above.
inline constexpr Color limit{0.60F, 0.0F, 0.0F};
}  // namespace colors

// The i-th palette colour, cycling after ten.
Color palette_color(std::size_t i);

// 8-bit RGB, rows top to bottom (PNG order), no padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  Image() = default;
  Image(int w, int h, Color fill = colors::white);

  std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  }
  // Copies `src` with its top-left corner at (x, y); parts outside this image are clipped.
  void blit(const Image& src, int x, int y);
};

// The image cut down to the smallest rectangle holding every pixel that differs from
// `background`, plus `margin` pixels around it (within the image). An image of background only
// comes back unchanged. For plots drawn to scale, whose pane leaves blank bands in a fixed-size
// render.
Image trimmed(const Image& image, Color background = colors::white, int margin = 0);

}  // namespace mrtsltp::report
