#include "mrtsltp/report/render/contact_sheet.hpp"

#include <algorithm>
#include <stdexcept>

#include "mrtsltp/report/render/png_writer.hpp"

namespace mrtsltp::report {

namespace {

Image shrink(const Image& src, int n) {
  Image out(src.width / n, src.height / n);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < n; ++dy) {
          for (int dx = 0; dx < n; ++dx) {
            sum += src.pixel(x * n + dx, y * n + dy)[c];
          }
        }
        out.pixel(x, y)[c] = static_cast<std::uint8_t>((sum + n * n / 2) / (n * n));
      }
    }
  }
  return out;
}

}  // namespace

Image contact_sheet(const std::vector<Image>& tiles, int columns, int downscale, int gap,
                    Color background) {
  if (tiles.empty() || columns < 1 || gap < 0 || downscale < 1) {
    throw std::invalid_argument(
        "contact sheet: needs at least one tile, one column, downscale >= 1 and gap >= 0");
  }
  const int tile_w = tiles.front().width;
  const int tile_h = tiles.front().height;
  for (const Image& t : tiles) {
    if (t.width != tile_w || t.height != tile_h) {
      throw std::invalid_argument("contact sheet: tiles differ in size (" + std::to_string(tile_w) +
                                  "x" + std::to_string(tile_h) + " and " + std::to_string(t.width) +
                                  "x" + std::to_string(t.height) + ")");
    }
  }
  if (tile_w / downscale < 1 || tile_h / downscale < 1) {
    throw std::invalid_argument("contact sheet: tiles are smaller than the downscale factor");
  }
  const int cols = std::min(columns, static_cast<int>(tiles.size()));
  const int rows = static_cast<int>((tiles.size() + cols - 1) / cols);
  const int cell_w = tile_w / downscale;
  const int cell_h = tile_h / downscale;
  Image sheet(gap + cols * (cell_w + gap), gap + rows * (cell_h + gap), background);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int col = static_cast<int>(i) % cols;
    const int row = static_cast<int>(i) / cols;
    sheet.blit(downscale == 1 ? tiles[i] : shrink(tiles[i], downscale), gap + col * (cell_w + gap),
               gap + row * (cell_h + gap));
  }
  return sheet;
}

void write_contact_sheet(const std::vector<Image>& tiles, int columns, const std::string& path,
                         int downscale, int gap, Color background) {
  write_png(path, contact_sheet(tiles, columns, downscale, gap, background));
}

}  // namespace mrtsltp::report
