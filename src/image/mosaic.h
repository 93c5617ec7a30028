#pragma once
// A labelled side-by-side mosaic: tiles of the same height placed left to right, each under a
// dark band with its label drawn in (DejaVu Sans through OIIO's text renderer; the font comes
// with Debian's fonts-dejavu-core, installed by tools/install-deps.sh).
#include <cstdint>
#include <string>
#include <vector>

#include "image/image_reader.h"

namespace iamatree::image {

struct MosaicTile {
    FloatImage display;  // display-encoded RGB in [0,1], 3 channels
    std::string label;
};

struct Rgb8Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // interleaved, row 0 at the top
};

// Throws an input error if the tiles differ in height or no label font is installed.
Rgb8Image compose_mosaic(const std::vector<MosaicTile>& tiles);

// The TrueType font used for labels; throws an input error naming the package if none exists.
std::string label_font_path();

}  // namespace iamatree::image
