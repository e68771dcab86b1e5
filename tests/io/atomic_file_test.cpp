// The one atomic writer: a file is complete under its name or absent, and a failure names the
// path and leaves nothing behind.
#include "mrtsltp/io/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace mrtsltp::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A fresh, empty directory for one test.
fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mrtsltp-io-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, WritesExactBytes) {
  const fs::path dir = scratch("bytes");
  const std::string bytes("line 1\n\0binary\xff", 15);
  write_file_atomic((dir / "f.bin").string(), bytes);
  EXPECT_EQ(read(dir / "f.bin"), bytes);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"f.bin"});
}

TEST(AtomicFile, AStreamLargerThanItsBufferArrivesWhole) {
  const fs::path dir = scratch("stream");
  std::string expected;
  {
    AtomicFile file((dir / "rows.csv").string());
    for (int i = 0; i < 100000; ++i) {
      const std::string row = std::to_string(i) + ",0.5\n";
      file.stream() << row;
      expected += row;
    }
    EXPECT_FALSE(fs::exists(dir / "rows.csv")) << "nothing under the name before commit()";
    file.commit();
  }
  EXPECT_EQ(read(dir / "rows.csv"), expected);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"rows.csv"});
}

TEST(AtomicFile, WithoutCommitTheTargetIsLeftAsItWas) {
  const fs::path dir = scratch("abandon");
  write_file_atomic((dir / "out.csv").string(), "old\n");
  {
    AtomicFile file((dir / "out.csv").string());
    file.stream() << "new, but never committed\n";
  }
  EXPECT_EQ(read(dir / "out.csv"), "old\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.csv"}) << "temporary file left";
}

TEST(AtomicFile, FailuresNameThePathAndLeaveNothingBehind) {
  const fs::path dir = scratch("fail");
  try {
    AtomicFile file((dir / "missing" / "out.csv").string());
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing/out.csv: cannot create the output file"));
  }
  fs::create_directory(dir / "taken");  // a directory is refused before anything is written
  try {
    write_file_atomic((dir / "taken").string(), "x");
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("taken: cannot write the output file: Is a directory"));
  }
  try {  // a directory that appears while writing: the rename onto it fails
    AtomicFile file((dir / "late").string());
    file.stream() << "x";
    fs::create_directory(dir / "late");
    file.commit();
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("late: cannot move the finished output into place"));
  }
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"late", "taken"})) << "temporary file left";
}

TEST(AtomicFile, ADeviceIsWrittenDirectly) {
  AtomicFile file("/dev/null");
  EXPECT_TRUE(file.direct());
  file.stream() << "anything\n";
  EXPECT_NO_THROW(file.commit());
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(AtomicFile, ThroughASymbolicLinkTheFileIsReplacedAndTheLinkStays) {
  const fs::path dir = scratch("link");
  write_file_atomic((dir / "real.csv").string(), "old\n");
  fs::create_symlink(dir / "real.csv", dir / "link.csv");
  write_file_atomic((dir / "link.csv").string(), "new\n");
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(read(dir / "real.csv"), "new\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.csv", "real.csv"}));
}

}  // namespace
}  // namespace mrtsltp::io
