// Where to put the text labels of a plot (limit lines, event markers) so that they cover neither
// each other nor the plotted data. Pixel coordinates, origin bottom-left as in mjrRect.
#pragma once

#include <vector>

namespace mrtsltp::report::detail {

struct Box {
  int x, y, w, h;
  bool overlaps(const Box& o, int gap) const {
    return x < o.x + o.w + gap && o.x < x + w + gap && y < o.y + o.h + gap && o.y < y + h + gap;
  }
  bool inside(const Box& o) const {
    return x >= o.x && y >= o.y && x + w <= o.x + o.w && y + h <= o.y + o.h;
  }
};

// A piece of a plotted line, in pixels.
struct Segment {
  double x0, y0, x1, y1;
};

// True if the segment passes through the box grown by `gap` on every side.
bool crosses(const Box& box, const Segment& s, int gap);

// The first of `candidates` (in order of preference) that lies inside `bounds` and is clear of
// the `placed` labels and of every line; if none is clear of the lines, the inside candidate
// clear of the labels that crosses the fewest segments (the earliest on a tie); if none is even
// that, the first candidate.
Box place_label(const std::vector<Box>& candidates, const Box& bounds,
                const std::vector<Box>& placed, const std::vector<Segment>& lines, int gap);

// The label of an event marker (a vertical line at pixel column x, `thickness` wide): it stands
// at its event, its left edge just right of the line, in the highest row (from the top of
// `bounds` down, rows of box_h + gap) clear of the `placed` labels and of the `lines`. Only where
// no box fits right of the line inside `bounds` (an event near the right edge) does it stand
// left of the line, its right edge against it. Neither clear: the row clear of the labels that
// crosses the fewest lines, on the same side.
Box place_event_label(int x, int thickness, int box_w, int box_h, const Box& bounds,
                      const std::vector<Box>& placed, const std::vector<Segment>& lines, int gap);

}  // namespace mrtsltp::report::detail
