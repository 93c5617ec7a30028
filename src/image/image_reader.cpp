#include "image/image_reader.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <memory>

#include "core/error.h"
#include "core/input_file.h"

namespace iamatree::image {

FloatImage read_float_image(const std::string& path) {
    require_regular_file(path);  // OIIO would block on a FIFO
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) throw_input_error(SourceLoc{path}, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 ||
        static_cast<long long>(spec.width) * spec.height > (1LL << 26))
        throw_input_error(SourceLoc{path}, "image size out of range (expected up to 64 Mpixel)");
    FloatImage img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
    if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
        throw_input_error(SourceLoc{path}, "cannot read image pixels: " + in->geterror());
    return img;
}

std::vector<std::uint8_t> opacity_bits(const FloatImage& img) {
    const int c = img.channels == 4 ? 3 : (img.channels == 2 ? 1 : 0);
    std::vector<std::uint8_t> bits(static_cast<std::size_t>(img.width) *
                                   static_cast<std::size_t>(img.height));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            bits[static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) +
                 static_cast<std::size_t>(x)] = img.at(x, y, c) >= 0.5f ? 1 : 0;
    return bits;
}

UvRect opacity_uv_bounds(const std::vector<std::uint8_t>& bits, int width, int height) {
    int x0 = width, x1 = -1, y0 = height, y1 = -1;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (bits[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(x)]) {
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
                y0 = std::min(y0, y);
                y1 = std::max(y1, y);
            }
    if (x1 < 0) return {};
    const auto w = static_cast<float>(width), h = static_cast<float>(height);
    return {static_cast<float>(x0) / w, static_cast<float>(x1 + 1) / w,
            1.0f - static_cast<float>(y1 + 1) / h, 1.0f - static_cast<float>(y0) / h};
}

}  // namespace iamatree::image
