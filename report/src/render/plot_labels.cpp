#include "plot_labels.hpp"

#include <algorithm>
#include <cstddef>

namespace mrtsltp::report::detail {

bool crosses(const Box& box, const Segment& s, int gap) {
  // Liang-Barsky: clip the segment's parameter range [0, 1] against the four sides.
  const double x_lo = box.x - gap, x_hi = box.x + box.w + gap;
  const double y_lo = box.y - gap, y_hi = box.y + box.h + gap;
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  double t0 = 0.0, t1 = 1.0;
  const double p[] = {-dx, dx, -dy, dy};
  const double q[] = {s.x0 - x_lo, x_hi - s.x0, s.y0 - y_lo, y_hi - s.y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) {
        return false;  // parallel to this side and outside it
      }
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) {
      return false;
    }
  }
  return true;
}

Box place_label(const std::vector<Box>& candidates, const Box& bounds,
                const std::vector<Box>& placed, const std::vector<Segment>& lines, int gap) {
  const Box* best = nullptr;
  std::size_t best_crossings = 0;
  for (const Box& c : candidates) {
    if (!c.inside(bounds) || std::any_of(placed.begin(), placed.end(),
                                         [&](const Box& o) { return c.overlaps(o, gap); })) {
      continue;
    }
    const auto crossings = static_cast<std::size_t>(std::count_if(
        lines.begin(), lines.end(), [&](const Segment& s) { return crosses(c, s, gap); }));
    if (crossings == 0) {
      return c;
    }
    if (best == nullptr || crossings < best_crossings) {
      best = &c;
      best_crossings = crossings;
    }
  }
  return best != nullptr ? *best : candidates.front();
}

Box place_event_label(int x, int thickness, int box_w, int box_h, const Box& bounds,
                      const std::vector<Box>& placed, const std::vector<Segment>& lines, int gap) {
  // One side only: a label on the left of its line reads as belonging to the time before it, and
  // between two events it is taken for the earlier one's.
  const bool right_fits = x + thickness + box_w <= bounds.x + bounds.w;
  const int left = right_fits ? x + thickness : x - thickness - box_w;
  std::vector<Box> candidates;
  for (int y = bounds.y + bounds.h - gap - box_h; y >= bounds.y; y -= box_h + gap) {
    candidates.push_back({left, y, box_w, box_h});
  }
  if (candidates.empty()) {
    candidates.push_back({left, bounds.y, box_w, box_h});
  }
  return place_label(candidates, bounds, placed, lines, gap);
}

}  // namespace mrtsltp::report::detail
