#pragma once
// Is an image file whole? A full decode of every pixel (OpenEXR and libpng report a truncated
// or corrupt file), and for EXRs that carry it, the pixelHash attribute recomputed from the
// decoded pixels (image/pixel_hash.h), so overwritten pixel data is caught too. Used by
// `iamatree check` and render --skip-existing.
#include <optional>
#include <string>

#include "image/image_header.h"

namespace iamatree::image {

enum class FileState { Missing, Torn, Whole };

struct ImageCheck {
    FileState state = FileState::Missing;
    std::string problem;  // Torn: what is wrong ("truncated: …", "pixelHash mismatch")
    ImageHeader header;   // Whole or Torn with a readable header
};

ImageCheck check_image_file(const std::string& path);

}  // namespace iamatree::image
