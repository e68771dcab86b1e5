// Output files are written completely or not at all, so a report killed half-way never leaves a
// truncated PNG or HTML behind that a later step would take for a good one.
#pragma once

#include <string>
#include <string_view>

namespace mrtsltp::io {

// Writes `bytes` to a temporary file next to `path`, flushes it to disk and renames it over
// `path` (atomic on POSIX file systems). On failure the temporary file is removed, `path` is left
// as it was, and std::runtime_error names the path and the system error.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace mrtsltp::io
