#pragma once
// The display-referred image of a Film (PNG or TIFF, 8 or 16 bits per channel, RGB or RGBA),
// through a view transform (view_transform.h) that is recorded in the file's metadata. Written
// to a temporary name and renamed.
//
// RGBA (transparent film): the film's colour is premultiplied by its alpha (as the EXR keeps
// it); PNG and TIFF expect straight (unassociated) alpha for display data, so the colour is
// divided by alpha first, then display-transformed; alpha itself is written linearly.
#include <filesystem>
#include <string>

#include "image/film.h"
#include "image/view_transform.h"

namespace iamatree::image {

struct DisplayImageOptions {
    ViewTransform view;
    int bit_depth = 8;   // 8 or 16 bits per channel
    bool alpha = false;  // RGBA instead of RGB
    double dpi = 0.0;    // > 0: PNG pHYs / TIFF X/YResolution in pixels per inch; 0: none
    std::string software = "iamatree";
    std::string content_hash;  // stored as the contentHash text attribute when not empty
};

// The format comes from the extension: .png, .tif or .tiff (anything else is an input error).
void write_display_image(const Film& film, const std::filesystem::path& path,
                         const DisplayImageOptions& options);

// The extensions write_display_image accepts, for messages: ".png, .tif, .tiff".
const char* display_image_extensions();

}  // namespace iamatree::image
