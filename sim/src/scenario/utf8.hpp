// UTF-8 validity of a scenario's text and of the file names it leads to. Everything a scenario
// holds ends up in summary.json (JSON is UTF-8) and in messages, so a byte that is not UTF-8 is
// refused where it is read, with its position, rather than discovered when the record is written.
#pragma once

#include <cstddef>
#include <string_view>

namespace mrtsltp::sim::scenario_detail {

// The length of the longest prefix of `text` that is well-formed UTF-8 (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF); text.size() when all of it is.
std::size_t valid_utf8_prefix(std::string_view text);

// 1-based line and column (in characters) of byte `offset` of `text`, whose bytes before it are
// valid UTF-8.
struct TextPosition {
  int line = 1, column = 1;
};
TextPosition position_of(std::string_view text, std::size_t offset);

}  // namespace mrtsltp::sim::scenario_detail
