// User text in messages: escaped, never raw, and cut when long (io/message_text.hpp).
#include "mrtsltp/io/message_text.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace mrtsltp::io {
namespace {

TEST(MessageText, ControlCharactersAreEscapedAndPrintableTextKept) {
  EXPECT_EQ(escaped("q1\r"), "q1\\r");
  EXPECT_EQ(escaped("\x1b[31mred\x1b[0m"), "\\x1b[31mred\\x1b[0m");
  EXPECT_EQ(escaped(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(escaped("tab\there\nnext\x7f"), "tab\\there\\nnext\\x7f");
  EXPECT_EQ(escaped("C:\\path with spaces, 'quotes'"), "C:\\path with spaces, 'quotes'");
  EXPECT_EQ(escaped("Gelenk q\xC3\xA4 \xE2\x86\x92 \xF0\x9F\x98\x80"),
            "Gelenk q\xC3\xA4 \xE2\x86\x92 \xF0\x9F\x98\x80");  // valid UTF-8 stays
}

TEST(MessageText, InvalidUtf8AndC1ControlsAreEscaped) {
  EXPECT_EQ(escaped("\xff"), "\\xff");
  EXPECT_EQ(escaped("\xC3"), "\\xc3");                    // truncated sequence
  EXPECT_EQ(escaped("\xC0\xAF"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(escaped("\xED\xA0\x80"), "\\xed\\xa0\\x80");  // a UTF-16 surrogate
  EXPECT_EQ(escaped("\xC2\x9B"
                    "2J"),
            "\\xc2\\x9b2J");                   // U+009B, the C1 control sequence introducer
  EXPECT_EQ(escaped("\xC2\xA0"), "\xC2\xA0");  // U+00A0 is printable
}

// No output byte of escaped() is a control character, whatever the input.
TEST(MessageText, NothingAControlCharacterEverGetsThrough) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text(random() % 64, '\0');
    for (char& c : text) c = static_cast<char>(random() % 256);
    const std::string out = escaped(text);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(out[i]);
      ASSERT_FALSE(c < 0x20 || c == 0x7f) << "byte " << i << " of trial " << trial;
      if (c == 0xC2 && i + 1 < out.size()) {
        const unsigned char next = static_cast<unsigned char>(out[i + 1]);
        ASSERT_FALSE(next >= 0x80 && next <= 0x9f) << "a C1 control in trial " << trial;
      }
    }
  }
}

TEST(MessageText, QuotedCutsLongTextAndSaysHowLong) {
  EXPECT_EQ(io::quoted("abc"), "'abc'");
  EXPECT_EQ(io::quoted(std::string(40, 'a')), "'" + std::string(40, 'a') + "'");
  EXPECT_EQ(io::quoted(std::string(41, 'a')), "'" + std::string(40, 'a') + "...' (41 bytes)");
  EXPECT_EQ(io::quoted(std::string(2'000'000, 'x')),
            "'" + std::string(40, 'x') + "...' (2000000 bytes)");
  // A cut never splits a UTF-8 character.
  std::string umlauts;
  for (int i = 0; i < 30; ++i) umlauts += "\xC3\xA4";
  EXPECT_EQ(io::quoted(umlauts), "'" + umlauts.substr(0, 40) + "...' (60 bytes)");
  EXPECT_EQ(io::quoted("a" + umlauts), "'a" + umlauts.substr(0, 38) + "...' (61 bytes)");
}

TEST(MessageText, OneLineIsShortKeepsBothEndsAndHasNoLineBreak) {
  EXPECT_EQ(one_line("in.csv:3:1: q1: 'x' is not a number"), "in.csv:3:1: q1: 'x' is not a number");
  EXPECT_EQ(one_line("first\nsecond\r\n"), "first\\nsecond\\r\\n");
  const std::string where = std::string(5000, 'd') + "/in.csv:3:1: ";
  const std::string line = one_line(where + "q1: value is not finite");
  EXPECT_LE(line.size(), kMaxMessageLine);
  EXPECT_EQ(line.substr(0, 10), "dddddddddd");
  EXPECT_EQ(line.substr(line.size() - 23), "q1: value is not finite");
  EXPECT_NE(line.find("[... "), std::string::npos);
  // Exactly at the limit nothing is cut; one byte more is.
  EXPECT_EQ(one_line(std::string(kMaxMessageLine, 'a')), std::string(kMaxMessageLine, 'a'));
  EXPECT_LE(one_line(std::string(kMaxMessageLine + 1, 'a')).size(), kMaxMessageLine);
  EXPECT_NE(one_line(std::string(kMaxMessageLine + 1, 'a')), std::string(kMaxMessageLine + 1, 'a'));
}

}  // namespace
}  // namespace mrtsltp::io
