#include "gl_draw.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <utility>

namespace mrtsltp::report::detail {

namespace {

// Legend geometry, in pixels; scaled by the font height so it suits 100% to 300% fonts.
struct LegendMetrics {
  int pad;
  int swatch;
  int gap;
  int row;
};
LegendMetrics legend_metrics(const mjrContext& con) {
  const int h = con.charHeight;
  return {h / 2, 2 * h, h / 2, h + h / 4};
}

}  // namespace

int line_thickness(const mjrContext& con) { return std::max(2, con.charHeight / 10); }

std::string ascii_for_gl(std::string_view text) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 11> kSymbols{{
      {"\u00b1", "+-"},
      {"\u00b0", "deg"},
      {"\u00b5", "u"},
      {"\u03bc", "u"},
      {"\u00b2", "^2"},
      {"\u00b3", "^3"},
      {"\u2212", "-"},
      {"\u2013", "-"},
      {"\u2014", "-"},
      {"\u00b7", "*"},
      {"\u00d7", "x"},
  }};
  std::string out;
  out.reserve(text.size());
  auto append = [&out](char c) {
    if (c == ' ' && (out.empty() || out.back() == ' ')) {
      return;  // collapse whitespace, drop leading
    }
    out.push_back(c);
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      append(byte >= 0x20 && byte < 0x7f ? static_cast<char>(byte) : ' ');
      ++i;
      continue;
    }
    bool mapped = false;
    for (const auto& [symbol, ascii] : kSymbols) {
      if (text.substr(i, symbol.size()) == symbol) {
        for (char c : ascii) {
          append(c);
        }
        i += symbol.size();
        mapped = true;
        break;
      }
    }
    if (!mapped) {
      append('?');
      ++i;
      while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) {
        ++i;  // skip the continuation bytes of the unknown UTF-8 character
      }
    }
  }
  while (!out.empty() && out.back() == ' ') {
    out.pop_back();
  }
  return out;
}

void copy_to_fixed_buffer(char* dst, std::size_t size, const std::string& text) {
  std::memset(dst, 0, size);
  std::memcpy(dst, text.data(), std::min(text.size(), size - 1));
}

int text_width(const mjrContext& con, const std::string& ascii_text) {
  int width = 0;
  for (char c : ascii_text) {
    width += con.charWidth[static_cast<unsigned char>(c) & 0x7f];
  }
  return width;
}

void fill_rect(int x, int y, int w, int h, Color c) {
  mjr_rectangle(mjrRect{x, y, w, h}, c.r, c.g, c.b, c.a);
}

void stroke_rect(int x, int y, int w, int h, int thickness, Color c) {
  fill_rect(x, y, w, thickness, c);
  fill_rect(x, y + h - thickness, w, thickness, c);
  fill_rect(x, y, thickness, h, c);
  fill_rect(x + w - thickness, y, thickness, h, c);
}

void draw_text(const mjrContext& con, int x, int y, const std::string& ascii_text, Color c) {
  if (ascii_text.empty()) {
    return;
  }
  // mjr_label centres the text in its rectangle; a rectangle of exactly the text's size puts it at
  // (x, y), and a transparent fill leaves the background alone.
  mjr_label(mjrRect{x, y, text_width(con, ascii_text), con.charHeight}, mjFONT_NORMAL,
            ascii_text.c_str(), 0, 0, 0, 0, c.r, c.g, c.b, &con);
}

int draw_text_box(const mjrContext& con, int x, int y, const std::string& ascii_text, Color text,
                  Color box, int pad) {
  const int w = text_width(con, ascii_text) + 2 * pad;
  fill_rect(x, y, w, con.charHeight + 2 * pad, box);
  draw_text(con, x + pad, y + pad, ascii_text, text);
  return w;
}

void draw_hline(int x0, int x1, int y, int thickness, LineStyle style, Color c) {
  if (x1 < x0) {
    std::swap(x0, x1);
  }
  const int bottom = y - thickness / 2;
  if (style == LineStyle::solid) {
    fill_rect(x0, bottom, x1 - x0 + 1, thickness, c);
    return;
  }
  const int dash = style == LineStyle::dashed ? 6 * thickness : thickness;
  const int period = dash + (style == LineStyle::dashed ? 4 * thickness : 2 * thickness);
  for (int x = x0; x <= x1; x += period) {
    fill_rect(x, bottom, std::min(dash, x1 - x + 1), thickness, c);
  }
}

void draw_vline(int x, int y0, int y1, int thickness, LineStyle style, Color c) {
  if (y1 < y0) {
    std::swap(y0, y1);
  }
  const int left = x - thickness / 2;
  if (style == LineStyle::solid) {
    fill_rect(left, y0, thickness, y1 - y0 + 1, c);
    return;
  }
  const int dash = style == LineStyle::dashed ? 6 * thickness : thickness;
  const int period = dash + (style == LineStyle::dashed ? 4 * thickness : 2 * thickness);
  for (int y = y1; y >= y0; y -= period) {  // start at the top, where event labels sit
    const int len = std::min(dash, y - y0 + 1);
    fill_rect(left, y - len + 1, thickness, len, c);
  }
}

LegendSize measure_legend(const mjrContext& con, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) {
    return {};
  }
  const LegendMetrics m = legend_metrics(con);
  int text = 0;
  for (const auto& e : entries) {
    text = std::max(text, text_width(con, e.text));
  }
  return {2 * m.pad + m.swatch + m.gap + text,
          2 * m.pad + static_cast<int>(entries.size()) * m.row};
}

void draw_legend(const mjrContext& con, const std::vector<LegendEntry>& entries, int x, int top) {
  const LegendSize size = measure_legend(con, entries);
  if (size.width == 0) {
    return;
  }
  const LegendMetrics m = legend_metrics(con);
  const int bottom = top - size.height;
  fill_rect(x, bottom, size.width, size.height, Color{1, 1, 1, 0.9F});
  stroke_rect(x, bottom, size.width, size.height, 1, Color{0.6F, 0.6F, 0.6F});
  const int thickness = line_thickness(con);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int row_bottom = top - m.pad - static_cast<int>(i + 1) * m.row;
    const int text_y = row_bottom + (m.row - con.charHeight) / 2;
    const int line_y = row_bottom + m.row / 2;
    // Solid swatches are drawn twice as thick as the plotted line so the colour reads at a glance.
    draw_hline(x + m.pad, x + m.pad + m.swatch, line_y,
               entries[i].style == LineStyle::solid ? 2 * thickness : thickness, entries[i].style,
               entries[i].color);
    draw_text(con, x + m.pad + m.swatch + m.gap, text_y, entries[i].text, colors::black);
  }
}

}  // namespace mrtsltp::report::detail
