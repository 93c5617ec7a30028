#pragma once
// Writing 8-bit sRGB images (PNG, TIFF, JPEG) without exposing OpenImageIO to other modules.
// Every image file of the project goes through one atomic OIIO write (image_output_oiio.h).
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace iamatree::image {

// Interleaved RGB, row 0 at the top; the format comes from the extension of `path`
// (.png, .tif/.tiff, .jpg/.jpeg; anything else is an input error). `attributes` are written as
// text metadata (e.g. {"Software", "iamatree 0.1"}). Written to a temporary name, then renamed.
void write_srgb8_image(const std::filesystem::path& path, int width, int height,
                       const std::vector<std::uint8_t>& rgb,
                       const std::vector<std::pair<std::string, std::string>>& attributes = {});

}  // namespace iamatree::image
