#include "mrtsltp/report/render/offscreen_context.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mrtsltp/report/render/figure_plot.hpp"
#include "report_test_support.hpp"

namespace mrtsltp::report {
namespace {

using test::count_near;
using ::testing::HasSubstr;

PlotSpec limit_plot() {
  PlotSpec spec;
  spec.title = "context check";
  spec.series = {{"s", colors::blue, {0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}}};
  spec.limits = {{"", 1.5}};
  return spec;
}

TEST(OffscreenContext, BufferHasTheRequestedSize) {
  OffscreenContext ctx = OffscreenContext::for_plots(800, 600);
  EXPECT_EQ(ctx.buffer_width(), 800);
  EXPECT_EQ(ctx.buffer_height(), 600);
  EXPECT_EQ(ctx.mujoco().currentBuffer, mjFB_OFFSCREEN);
  EXPECT_NE(ctx.model(), nullptr);
  EXPECT_NO_THROW(ctx.require_fits(800, 600, "x"));
  EXPECT_THROW(ctx.require_fits(801, 600, "x"), std::invalid_argument);
}

// MuJoCo's own failure (here: a framebuffer larger than llvmpipe allows) must become an exception,
// not exit the process, and leave the library usable.
TEST(OffscreenContext, MujocoFailureIsAnExceptionAndTheProcessRecovers) {
  try {
    OffscreenContext::for_plots(40000, 100);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("mjr_makeContext failed"));
  }
  OffscreenContext ctx = OffscreenContext::for_plots(640, 480);
  const Image img = render_plot(ctx, limit_plot(), 640, 480);
  EXPECT_GT(count_near(img, colors::blue, test::whole(img)), 200);
}

TEST(OffscreenContext, ContextsCoexistAndSurviveAMove) {
  OffscreenContext a = OffscreenContext::for_plots(1280, 720);
  const Image first = render_plot(a, limit_plot(), 640, 360);
  OffscreenContext b = OffscreenContext::for_plots(640, 360);
  const Image from_b = render_plot(b, limit_plot(), 640, 360);
  const Image again = render_plot(a, limit_plot(), 640, 360);
  EXPECT_EQ(first.rgb, again.rgb);
  EXPECT_EQ(first.rgb, from_b.rgb);

  OffscreenContext moved = std::move(a);
  EXPECT_EQ(render_plot(moved, limit_plot(), 640, 360).rgb, first.rgb);
}

// Rows of odd widths are not padded on read-back (mjr_makeContext sets GL_PACK_ALIGNMENT to 1; a
// padded read would shear the image) and come out top-down: the horizontal limit line stays one
// horizontal band, and the title is at the top.
TEST(OffscreenContext, ReadBackOfOddWidthsIsNeitherShearedNorUpsideDown) {
  const Image img = render_plot(test::plot_context(), limit_plot(), 801, 451);
  std::vector<int> rows;
  for (int y = 0; y < img.height; ++y) {
    if (count_near(img, colors::limit, {0, y, img.width, y + 1}) > img.width / 4) {
      rows.push_back(y);
    }
  }
  ASSERT_FALSE(rows.empty());
  EXPECT_LE(rows.back() - rows.front(), 6) << "the limit line is sheared over several rows";
  EXPECT_LT(rows.front(), img.height / 2) << "y = 1.5 is the top of the data: upper half";
  EXPECT_GT(count_near(img, colors::black, {img.width / 4, 0, img.width * 3 / 4, 40}, 100), 50);
}

}  // namespace
}  // namespace mrtsltp::report
