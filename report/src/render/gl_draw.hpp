// Small 2-D drawing helpers on top of MuJoCo's renderer, in framebuffer pixels (origin bottom-left,
// as mjrRect). Shared by plots (legend, limit lines, event markers) and frames (label, legend).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <string_view>
#include <vector>

#include "mrtsltp/report/render/image.hpp"

namespace mrtsltp::report::detail {

// MuJoCo's font tables cover ASCII only (charWidth[127]; other bytes index past the end), and
// mjvFigure reads two spaces in a title as a subplot separator. Maps common symbols to ASCII
// ("±" -> "+-", "°" -> "deg", "µ" -> "u", "²" -> "^2"), anything else non-ASCII to '?', and
// collapses runs of whitespace.
std::string ascii_for_gl(std::string_view text);

// Copies `text` into a fixed MuJoCo char buffer, zero-filling the rest: mjvFigure reads its
// title as a whole buffer, so a shorter title must not leave the end of a longer one behind.
void copy_to_fixed_buffer(char* dst, std::size_t size, const std::string& text);

int text_width(const mjrContext& con, const std::string& ascii_text);

void fill_rect(int x, int y, int w, int h, Color c);
void stroke_rect(int x, int y, int w, int h, int thickness, Color c);
// Draws ASCII text with its bottom-left corner at (x, y), no background.
void draw_text(const mjrContext& con, int x, int y, const std::string& ascii_text, Color c);
// Text on a filled box with `pad` pixels around it; returns the box width.
int draw_text_box(const mjrContext& con, int x, int y, const std::string& ascii_text, Color text,
                  Color box, int pad);

// Width of plotted lines and limit lines: 2 px at 100%, more for larger fonts.
int line_thickness(const mjrContext& con);

enum class LineStyle { solid, dashed, dotted };
// Horizontal or vertical line, `thickness` pixels wide, centred on y (or x).
void draw_hline(int x0, int x1, int y, int thickness, LineStyle style, Color c);
void draw_vline(int x, int y0, int y1, int thickness, LineStyle style, Color c);

struct LegendEntry {
  std::string text;  // ASCII
  Color color;
  LineStyle style = LineStyle::solid;
};
struct LegendSize {
  int width = 0;
  int height = 0;
};
LegendSize measure_legend(const mjrContext& con, const std::vector<LegendEntry>& entries);
// A white box with a grey border, one row per entry: a line swatch in the entry's colour and
// style, then black text. (x, top) is the box's top-left corner.
void draw_legend(const mjrContext& con, const std::vector<LegendEntry>& entries, int x, int top);

}  // namespace mrtsltp::report::detail
