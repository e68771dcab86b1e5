// Several frames (e.g. the robot at chosen times, each labelled with its time by render_frame) in
// one image.
#pragma once

#include <string>
#include <vector>

#include "mrtsltp/report/render/image.hpp"

namespace mrtsltp::report {

// Tiles equally sized images row by row, `columns` per row, `gap` pixels of `background` between
// and around them. With downscale = n > 1 each tile is first reduced n times by averaging n x n
// pixels: frames rendered at full size, labels and legend included, then read as well at a fraction
// of the size (the font is fixed when the context is made, so rendering small would not shrink it).
// Throws std::invalid_argument for no tiles, tiles of different sizes, columns < 1 or downscale
// < 1.
Image contact_sheet(const std::vector<Image>& tiles, int columns, int downscale = 1, int gap = 8,
                    Color background = colors::white);

// contact_sheet, then write_png (atomic, fast zlib level).
void write_contact_sheet(const std::vector<Image>& tiles, int columns, const std::string& path,
                         int downscale = 1, int gap = 8, Color background = colors::white);

}  // namespace mrtsltp::report
