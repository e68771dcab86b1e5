// The one XML escaping of both JUnit writers (a run's junit.xml and a suite's).
#include "files/xml_text.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

namespace mrtsltp::report {
namespace {

// An independent decoder of the five entities and of decimal character references below 128:
// what an XML parser makes of the escaped text. Throws on anything else after '&'.
std::string xml_unescape(const std::string& text) {
  static const std::map<std::string, char> kEntities = {
      {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '&') {
      out += text[i];
      continue;
    }
    const std::size_t end = text.find(';', i);
    if (end == std::string::npos) throw std::runtime_error("unterminated reference");
    const std::string name = text.substr(i + 1, end - i - 1);
    if (name.size() > 1 && name[0] == '#') {
      const int code = std::stoi(name.substr(1));
      if (code >= 128) throw std::runtime_error("unexpected reference " + name);
      out += static_cast<char>(code);
    } else {
      out += kEntities.at(name);
    }
    i = end;
  }
  return out;
}

TEST(XmlEscape, MarkupAndLineBreaksBecomeReferences) {
  EXPECT_EQ(xml_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c'");
  EXPECT_EQ(xml_escape("line 1\nline 2\r\tx"), "line 1&#10;line 2&#13;&#9;x");
  EXPECT_EQ(xml_escape(std::string("nul\0bell\a", 9)), "nul?bell?");
  EXPECT_EQ(xml_escape("\xc3\xa9 \xe2\x89\xa4 0.25 s"), "\xc3\xa9 \xe2\x89\xa4 0.25 s");  // UTF-8
  EXPECT_EQ(xml_escape(""), "");
}

// Over random byte strings: the result holds no markup character and no raw control character
// (so it is a valid attribute value that keeps its line breaks), and decodes to the input with
// only the characters XML 1.0 cannot hold replaced.
TEST(XmlEscape, RandomTextRoundTripsThroughAnAttributeValue) {
  std::mt19937 random(14);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 40);
  for (int n = 0; n < 2000; ++n) {
    std::string text;
    for (int i = length(random); i > 0; --i) text += static_cast<char>(byte(random));
    const std::string escaped = xml_escape(text);
    for (const char c : escaped) {
      ASSERT_EQ(std::string("<>\"").find(c), std::string::npos) << n;
      ASSERT_GE(static_cast<unsigned char>(c), 0x20) << n;
    }
    std::string expected = text;
    for (char& c : expected) {
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') c = '?';
    }
    ASSERT_EQ(xml_unescape(escaped), expected) << n;
  }
}

}  // namespace
}  // namespace mrtsltp::report
