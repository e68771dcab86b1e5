// Event labels stand at their events: right of the line from its edge, whatever else is placed;
// left of it, against it, only where the pane's right edge leaves no room.
#include "render/plot_labels.hpp"

#include <gtest/gtest.h>

#include <random>

namespace mrtsltp::report::detail {
namespace {

constexpr int kThickness = 2, kGap = 3;
const Box kPane{100, 50, 800, 400};

TEST(PlotLabels, AnEventLabelStartsAtItsLine) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> column(kPane.x, kPane.x + kPane.w - 1);
  std::uniform_int_distribution<int> width(20, 400), count(0, 6);
  for (int trial = 0; trial < 2000; ++trial) {
    const int x = column(rng), w = width(rng), h = 30;
    // Other labels and data anywhere in the pane.
    std::vector<Box> placed;
    for (int i = count(rng); i > 0; --i)
      placed.push_back({column(rng) - 100, kPane.y + (column(rng) % kPane.h), width(rng), h});
    std::vector<Segment> lines;
    for (int i = count(rng); i > 0; --i)
      lines.push_back({double(column(rng)), double(kPane.y + column(rng) % kPane.h),
                       double(column(rng)), double(kPane.y + column(rng) % kPane.h)});
    const Box b = place_event_label(x, kThickness, w, h, kPane, placed, lines, kGap);
    if (x + kThickness + w <= kPane.x + kPane.w) {
      ASSERT_EQ(b.x, x + kThickness) << "trial " << trial << ": right of its line";
    } else {
      ASSERT_EQ(b.x + b.w, x - kThickness) << "trial " << trial << ": against its line";
    }
    ASSERT_GE(b.y, kPane.y);
    ASSERT_LE(b.y + b.h, kPane.y + kPane.h);
  }
}

// The 4.3 tuning run's plot: a limit label in the top right, events at 0.4 s and 1.5 s. The top
// row right of 1.5 s is taken, so the label goes a row down, still right of its line, and never
// into the interval before it (where it was taken for the 0.4 s event's).
TEST(PlotLabels, ABlockedRowMovesTheLabelDownNotToTheOtherSide) {
  const int x = 560, w = 250, h = 30;
  const Box limit_label{600, kPane.y + kPane.h - kGap - h, 280, h};
  const Box b = place_event_label(x, kThickness, w, h, kPane, {limit_label}, {}, kGap);
  EXPECT_EQ(b.x, x + kThickness);
  EXPECT_LT(b.y, limit_label.y);
  EXPECT_FALSE(b.overlaps(limit_label, kGap));
}

TEST(PlotLabels, NearTheRightEdgeTheLabelStandsLeftAgainstItsLine) {
  const int x = kPane.x + kPane.w - 10, w = 120, h = 30;
  const Box b = place_event_label(x, kThickness, w, h, kPane, {}, {}, kGap);
  EXPECT_EQ(b.x + b.w, x - kThickness);
  EXPECT_EQ(b.y, kPane.y + kPane.h - kGap - h) << "the top row";
}

}  // namespace
}  // namespace mrtsltp::report::detail
