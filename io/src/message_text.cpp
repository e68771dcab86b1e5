#include "mrtsltp/io/message_text.hpp"

#include <cstdio>

namespace mrtsltp::io {

namespace {

// The length of the valid UTF-8 sequence at the start of `text` that encodes a printable code
// point (not a C1 control, U+0080..U+009F), or 0.
std::size_t printable_utf8_length(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  std::size_t length = 0;
  unsigned int code = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    code = lead & 0x1Fu;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    code = lead & 0x0Fu;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    code = lead & 0x07u;
  } else {
    return 0;
  }
  if (text.size() < length) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(i) & 0xC0u) != 0x80u) return 0;
    code = (code << 6) | (byte(i) & 0x3Fu);
  }
  // Overlong forms, UTF-16 surrogates and code points past U+10FFFF are not valid UTF-8.
  const unsigned int smallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < smallest[length] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return 0;
  if (code <= 0x9F) return 0;  // C1 controls: a terminal acts on them (U+009B is CSI)
  return length;
}

}  // namespace

std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
    } else if (c == '\t') {
      out += "\\t";
      ++i;
    } else if (c == '\n') {
      out += "\\n";
      ++i;
    } else if (c == '\r') {
      out += "\\r";
      ++i;
    } else if (const std::size_t n = c >= 0x80 ? printable_utf8_length(text.substr(i)) : 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
      ++i;
    }
  }
  return out;
}

std::string quoted(std::string_view text) {
  if (text.size() <= kMaxShownText) return "'" + escaped(text) + "'";
  // Cut at a character boundary: back off UTF-8 continuation bytes.
  std::size_t cut = kMaxShownText;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0u) == 0x80u) --cut;
  return "'" + escaped(text.substr(0, cut)) + "...' (" + std::to_string(text.size()) + " bytes)";
}

std::string one_line(std::string_view message) {
  std::string line = escaped(message);
  if (line.size() <= kMaxMessageLine) return line;
  // Keep the start (where) and the end (what), cut at character boundaries.
  constexpr std::size_t kHead = 180, kTail = 80;
  std::size_t head = kHead, tail = line.size() - kTail;
  while (head > 0 && (static_cast<unsigned char>(line[head]) & 0xC0u) == 0x80u) --head;
  while (tail < line.size() && (static_cast<unsigned char>(line[tail]) & 0xC0u) == 0x80u) ++tail;
  return line.substr(0, head) + "[... " + std::to_string(tail - head) + " bytes ...]" +
         line.substr(tail);
}

}  // namespace mrtsltp::io
