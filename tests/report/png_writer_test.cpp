#include "mrtsltp/report/png_writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "mrtsltp/report/atomic_file.hpp"
#include "report_test_support.hpp"

namespace mrtsltp::report {
namespace {

using test::readPng;
using test::ScratchDir;
using ::testing::HasSubstr;

Image randomImage(int w, int h, unsigned seed) {
  Image img(w, h);
  std::mt19937 rng(seed);
  for (auto& v : img.rgb) {
    v = static_cast<std::uint8_t>(rng());
  }
  return img;
}

std::vector<std::string> listDir(const std::filesystem::path& dir) {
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
    const Image img = randomImage(37, 23, 5 + level);
    const std::string path = dir.file("round_trip.png");
    writePng(path, img, level);
    const Image back = readPng(path);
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
  writePng(dir.file("top.png"), img);
  const Image back = readPng(dir.file("top.png"));
  EXPECT_EQ(back.pixel(0, 0)[1], 0);
  EXPECT_EQ(back.pixel(0, 1)[1], 255);
}

TEST(PngWriter, LeavesOnlyTheFinalFileBehind) {
  ScratchDir dir;
  writePng(dir.file("a.png"), randomImage(16, 16, 1));
  writePng(dir.file("a.png"), randomImage(16, 16, 2));  // overwrite
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"a.png"});
  EXPECT_EQ(readPng(dir.file("a.png")).rgb, randomImage(16, 16, 2).rgb);
}

TEST(PngWriter, FailedWriteLeavesTargetAndDirectoryUntouched) {
  ScratchDir dir;
  std::filesystem::create_directory(dir.path() / "taken");  // rename onto a directory fails
  try {
    writePng(dir.file("taken"), randomImage(8, 8, 3));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("taken"));
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "taken"));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"taken"}) << "temporary file left";

  EXPECT_THROW(writePng(dir.file("missing/dir/x.png"), randomImage(8, 8, 3)), std::runtime_error);
}

TEST(PngWriter, RejectsBadImagesAndLevels) {
  EXPECT_THROW(encodePng(Image{}), std::invalid_argument);
  Image broken(4, 4);
  broken.rgb.pop_back();
  EXPECT_THROW(encodePng(broken), std::invalid_argument);
  EXPECT_THROW(encodePng(Image(4, 4), 10), std::invalid_argument);
  EXPECT_THROW(Image(0, 5), std::invalid_argument);
}

TEST(AtomicFile, WritesExactBytes) {
  ScratchDir dir;
  const std::string bytes("line 1\n\0binary\xff", 15);
  writeFileAtomic(dir.file("f.bin"), bytes);
  std::ifstream in(dir.file("f.bin"), std::ios::binary);
  const std::string back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(back, bytes);
}

}  // namespace
}  // namespace mrtsltp::report
