// User text inside an error message (docs/cli.md, "Exit status and errors"): a message is one
// short line on a terminal, so what the user gave (a CSV field, a header name, a file name, an
// option's value) is shown with its control characters and invalid UTF-8 escaped (\r, \t, \x1b),
// never raw, and cut when long, saying how long it was.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mrtsltp::io {

// The longest piece of user text a message shows, and the longest message line.
constexpr std::size_t kMaxShownText = 40;
constexpr std::size_t kMaxMessageLine = 300;

// `text` with every byte that is not printable escaped: \t, \n, \r, \\x1b style for the other
// control characters (C0, DEL and C1) and for bytes that are not valid UTF-8. Valid UTF-8 letters
// are kept. Backslashes are kept as they are.
std::string escaped(std::string_view text);

// escaped(text), quoted with ', cut after kMaxShownText characters of the original:
// 'aaaa...' (200000000 bytes).
std::string quoted(std::string_view text);

// A whole message as one line of at most kMaxMessageLine bytes: escaped, and when longer, its
// middle replaced by "[... N bytes ...]" so that both the place (the start) and the reason (the
// end) stay visible.
std::string one_line(std::string_view message);

}  // namespace mrtsltp::io
