#include "image/display_frame.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "core/input_file.h"

namespace iamatree::image {
namespace {

std::uint8_t to_byte(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

bool is_scene_linear(const OIIO::ImageInput& in) {
    return std::string(in.format_name()) == "openexr";
}

}  // namespace

void encode_display_rgb8(const float* linear, std::size_t count, int stride,
                         const ViewTransform& view, std::uint8_t* out) {
    for (std::size_t i = 0; i < count; ++i) {
        const float* p = linear + i * static_cast<std::size_t>(stride);
        const Vec3f d = view.apply(Vec3f(p[0], p[1], p[2]));
        for (int k = 0; k < 3; ++k) out[i * 3 + k] = to_byte(d[k]);
    }
}

DisplayFrame read_display_frame(const std::string& path, const ViewTransform& view, bool alpha) {
    require_regular_file(path);  // OIIO would block on a FIFO
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) throw_input_error(SourceLoc{path}, "cannot read frame: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels < 3 ||
        static_cast<long long>(spec.width) * spec.height > (1LL << 26))
        throw_input_error(SourceLoc{path},
                          "frame size or channels out of range (expected RGB or RGBA, up to 64 "
                          "Mpixel)");
    const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height;
    const int has_alpha = spec.alpha_channel >= 0 ? 1 : 0;
    DisplayFrame frame{spec.width, spec.height, alpha ? 4 : 3, {}};
    frame.pixels.resize(count * frame.channels);
    if (int rate[2] = {0, 0}; spec.getattribute("FramesPerSecond", OIIO::TypeRational, rate) &&
                              rate[0] > 0 && rate[1] > 0)
        frame.fps = static_cast<double>(rate[0]) / rate[1];
    // R,G,B(,A) are the first channels of both our EXRs (docs/RENDERING.md) and PNGs.
    const int read_channels = 3 + has_alpha;
    if (!is_scene_linear(*in)) {  // display-referred already: bytes straight from the decoder
        std::vector<std::uint8_t> px(count * read_channels);
        if (!in->read_image(0, 0, 0, read_channels, OIIO::TypeDesc::UINT8, px.data()))
            throw_input_error(SourceLoc{path}, "cannot read frame pixels: " + in->geterror());
        for (std::size_t i = 0; i < count; ++i) {
            std::copy_n(&px[i * read_channels], 3, &frame.pixels[i * frame.channels]);
            if (alpha) frame.pixels[i * 4 + 3] = has_alpha ? px[i * read_channels + 3] : 255;
        }
        return frame;
    }
    std::vector<float> px(count * read_channels);
    if (!in->read_image(0, 0, 0, read_channels, OIIO::TypeDesc::FLOAT, px.data()))
        throw_input_error(SourceLoc{path}, "cannot read frame pixels: " + in->geterror());
    std::vector<std::uint8_t> rgb(count * 3);
    encode_display_rgb8(px.data(), count, read_channels, view, rgb.data());
    for (std::size_t i = 0; i < count; ++i) {
        std::copy_n(&rgb[i * 3], 3, &frame.pixels[i * frame.channels]);
        if (alpha) frame.pixels[i * 4 + 3] = has_alpha ? to_byte(px[i * read_channels + 3]) : 255;
    }
    return frame;
}

}  // namespace iamatree::image
