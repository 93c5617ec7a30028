#pragma once
// What a finished image file says about itself (size, channels, metadata), for resuming and
// checking frames (render --skip-existing) without exposing OpenImageIO to other modules.
#include <map>
#include <optional>
#include <string>

namespace iamatree::image {

struct ImageHeader {
    int width = 0, height = 0, channels = 0;
    // Every string and integer attribute, integers as decimal text ("samplesPerPixel" -> "48"),
    // and a TIFF's ImageDescription attributes (tiff_description.h).
    std::map<std::string, std::string> attributes;
    std::string attribute(const std::string& name) const {
        auto it = attributes.find(name);
        return it == attributes.end() ? std::string() : it->second;
    }
};

// The header of an image file, or nothing when it is missing or not a readable image.
std::optional<ImageHeader> read_image_header(const std::string& path);

}  // namespace iamatree::image
