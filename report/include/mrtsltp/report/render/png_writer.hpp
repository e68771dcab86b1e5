// PNG encoding with libpng, tuned for speed: a fast zlib level costs ~20 ms for a 1280x720 image
// where the default level 6 costs ~36 ms, for files only slightly larger.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrtsltp/report/render/image.hpp"

namespace mrtsltp::report {

inline constexpr int kFastPngLevel = 2;

// 8-bit RGB PNG of `image`; zlib_level 0 (store) to 9 (smallest). Throws std::invalid_argument
// for an empty or inconsistent image, std::runtime_error if libpng fails.
std::vector<std::uint8_t> encode_png(const Image& image, int zlib_level = kFastPngLevel);

// encode_png, then write_file_atomic: `path` holds the complete PNG or is left untouched.
void write_png(const std::string& path, const Image& image, int zlib_level = kFastPngLevel);

}  // namespace mrtsltp::report
