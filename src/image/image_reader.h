#pragma once
// Reading images for the renderer (environment maps, leaf opacity masks) through OIIO, so no
// other module needs OIIO. Pixels as float, row 0 at the top, channels interleaved.
#include <cstdint>
#include <string>
#include <vector>

namespace iamatree::image {

struct FloatImage {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;
    float at(int x, int y, int c) const {
        return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
    }
};

// Throws an input error naming the file if it is missing or unreadable.
FloatImage read_float_image(const std::string& path);

// An opacity mask as one byte per texel, row by row: 1 where opacity >= 0.5, else 0; opacity is
// the alpha channel if there is one (2 or 4 channels), else the first. The leaf outline test of
// both renderers.
std::vector<std::uint8_t> opacity_bits(const FloatImage& image);

// The uv rectangle of a leaf quad that the inside texels of `bits` (width × height, row 0 =
// the leaf tip at v = 1) cover: texel x spans u in [x/w, (x+1)/w), row y spans v in
// (1 - (y+1)/h, 1 - y/h]; the whole square [0,1]² when nothing is inside.
struct UvRect {
    float u0 = 0.0f, u1 = 1.0f, v0 = 0.0f, v1 = 1.0f;
};
UvRect opacity_uv_bounds(const std::vector<std::uint8_t>& bits, int width, int height);

}  // namespace iamatree::image
