#include "mrtsltp/report/render/png_writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "report_test_support.hpp"

namespace mrtsltp::report {
namespace {

using test::read_png;
using test::ScratchDir;
using ::testing::HasSubstr;

Image random_image(int w, int h, unsigned seed) {
  Image img(w, h);
  std::mt19937 rng(seed);
  for (auto& v : img.rgb) {
    v = static_cast<std::uint8_t>(rng());
  }
  return img;
}

std::vector<std::string> list_dir(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// An odd width checks that rows are not padded; random pixels defeat any lossy shortcut.
TEST(PngWriter, RoundTripPreservesSizeAndEveryPixel) {
  ScratchDir dir;
  for (int level : {0, kFastPngLevel, 9}) {
    const Image img = random_image(37, 23, 5 + level);
    const std::string path = dir.file("round_trip.png");
    write_png(path, img, level);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.rgb, img.rgb) << "level " << level;
  }
}

TEST(PngWriter, TopRowComesFirst) {
  ScratchDir dir;
  Image img(4, 2, colors::white);
  img.pixel(0, 0)[0] = 255;
  img.pixel(0, 0)[1] = 0;
  img.pixel(0, 0)[2] = 0;
  write_png(dir.file("top.png"), img);
  const Image back = read_png(dir.file("top.png"));
  EXPECT_EQ(back.pixel(0, 0)[1], 0);
  EXPECT_EQ(back.pixel(0, 1)[1], 255);
}

TEST(PngWriter, LeavesOnlyTheFinalFileBehind) {
  ScratchDir dir;
  write_png(dir.file("a.png"), random_image(16, 16, 1));
  write_png(dir.file("a.png"), random_image(16, 16, 2));  // overwrite
  EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"a.png"});
  EXPECT_EQ(read_png(dir.file("a.png")).rgb, random_image(16, 16, 2).rgb);
}

TEST(PngWriter, FailedWriteLeavesTargetAndDirectoryUntouched) {
  ScratchDir dir;
  std::filesystem::create_directory(dir.path() / "taken");  // rename onto a directory fails
  try {
    write_png(dir.file("taken"), random_image(8, 8, 3));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("taken"));
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "taken"));
  EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"taken"}) << "temporary file left";

  EXPECT_THROW(write_png(dir.file("missing/dir/x.png"), random_image(8, 8, 3)), std::runtime_error);
}

TEST(PngWriter, RejectsBadImagesAndLevels) {
  EXPECT_THROW(encode_png(Image{}), std::invalid_argument);
  Image broken(4, 4);
  broken.rgb.pop_back();
  EXPECT_THROW(encode_png(broken), std::invalid_argument);
  EXPECT_THROW(encode_png(Image(4, 4), 10), std::invalid_argument);
  EXPECT_THROW(Image(0, 5), std::invalid_argument);
}

TEST(Trimmed, CutsToTheDrawnPixelsPlusMargin) {
  Image img(100, 60, colors::white);
  img.blit(Image(10, 5, colors::blue), 30, 20);
  const Image t = trimmed(img, colors::white, 3);
  EXPECT_EQ(t.width, 16);
  EXPECT_EQ(t.height, 11);
  EXPECT_EQ(t.pixel(3, 3)[2], 180);                         // blue's first pixel
  EXPECT_EQ(trimmed(img, colors::white, 50).width, 90);     // 0 .. 39 + 50: clipped on the left
  EXPECT_EQ(trimmed(Image(7, 7, colors::white)).width, 7);  // nothing drawn: unchanged
}

}  // namespace
}  // namespace mrtsltp::report
