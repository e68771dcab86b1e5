// The position CSV reader's bounds and messages (io/position_table.hpp): a line longer than
// kMaxLineBytes is refused after reading at most one byte past the limit, and what the user wrote
// reaches a message escaped and cut.
#include "mrtsltp/io/position_table.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <streambuf>
#include <string>

namespace mrtsltp::io {
namespace {

// An input of `size` bytes of `fill` after `prefix`, generated as it is read (nothing stored),
// counting what the reader took.
class GeneratedInput : public std::streambuf {
 public:
  GeneratedInput(std::string prefix, char fill, std::size_t size)
      : prefix_(std::move(prefix)), fill_(fill), size_(size) {}
  std::size_t bytes_read() const { return position_; }

 protected:
  int_type underflow() override {
    if (position_ >= size_) return traits_type::eof();
    return traits_type::to_int_type(at(position_));
  }
  int_type uflow() override {
    if (position_ >= size_) return traits_type::eof();
    return traits_type::to_int_type(at(position_++));
  }

 private:
  char at(std::size_t i) const { return i < prefix_.size() ? prefix_[i] : fill_; }
  std::string prefix_;
  char fill_;
  std::size_t size_, position_ = 0;
};

std::string error_of(std::istream& in) {
  try {
    read_position_table(in, "in.csv");
  } catch (const PositionTableError& e) {
    return e.what();
  }
  return "";
}

TEST(PositionTableLines, A200MegabyteLineIsRefusedAfterReadingJustPastTheLimit) {
  for (const char* prefix : {"", "q1,q2\n0,0\n", "q1\n# a comment\n"}) {
    GeneratedInput input(prefix, 'a', 200'000'000);
    std::istream in(&input);
    const std::string error = error_of(in);
    const int line = std::string(prefix).empty() ? 1 : 3;
    EXPECT_EQ(error, "in.csv:" + std::to_string(line) +
                         ":65537: the line is longer than 65536 "
                         "bytes, the longest a position CSV may have")
        << prefix;
    EXPECT_LE(input.bytes_read(), std::string(prefix).size() + kMaxLineBytes + 1) << prefix;
  }
}

TEST(PositionTableLines, ALineOfExactlyTheLimitIsRead) {
  // A comment line of kMaxLineBytes is within the limit; one byte more is not.
  for (const std::size_t length : {kMaxLineBytes, kMaxLineBytes + 1}) {
    std::stringstream in("q1\n#" + std::string(length - 1, 'c') + "\n0\n1\n");
    const std::string error = error_of(in);
    EXPECT_EQ(error.empty(), length == kMaxLineBytes) << length << ": " << error;
  }
}

TEST(PositionTableMessages, HeaderNamesAndValuesAreEscapedAndCut) {
  std::stringstream control("q1,q\x1b[2J\r\n0,0\n");
  EXPECT_EQ(error_of(control),
            "in.csv:1:4: 'q\\x1b[2J': unknown column (expected q1..qN, and optionally t or vf); is "
            "the header line missing?");
  std::stringstream long_name("q1," + std::string(1000, 'z') + "\n0,0\n");
  EXPECT_EQ(error_of(long_name), "in.csv:1:4: '" + std::string(40, 'z') +
                                     "...' (1000 bytes): unknown column (expected q1..qN, and "
                                     "optionally t or vf); is the header line missing?");
  std::stringstream value("q1\n0\n" + std::string(60, '7') + "x\n");
  EXPECT_EQ(error_of(value),
            "in.csv:3:1: q1: '" + std::string(40, '7') + "...' (61 bytes) is not a number");
}

TEST(PositionTableMessages, EveryRowErrorNamesItsColumn) {
  PositionTableRules rules;
  rules.max_rows = 2;
  std::stringstream rows("q1\n0\n1\n2\n");
  try {
    read_position_table(rows, "in.csv", rules);
    ADD_FAILURE() << "three rows accepted";
  } catch (const PositionTableError& e) {
    EXPECT_STREQ(e.what(), "in.csv:4:1: more than 2 rows");
  }
  rules = {};
  rules.check_position = [](int axis, double q) {
    return axis == 1 && q > 1 ? std::string("beyond the joint's range") : std::string();
  };
  std::stringstream range("q2,q1\n0,0\n 2 , 1\n");
  try {
    read_position_table(range, "in.csv", rules);
    ADD_FAILURE() << "a position out of range accepted";
  } catch (const PositionTableError& e) {
    EXPECT_STREQ(e.what(), "in.csv:3:2: q2: beyond the joint's range");
  }
  // The last row's feed starts no segment: not checked.
  std::stringstream feeds("q1,vf\n0,1\n1,0\n");
  EXPECT_EQ(error_of(feeds), "");
}

}  // namespace
}  // namespace mrtsltp::io
