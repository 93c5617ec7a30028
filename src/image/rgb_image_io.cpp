#include "image/rgb_image_io.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <memory>

#include "core/error.h"
#include "core/input_file.h"
#include "image/image_output_oiio.h"

namespace iamatree::image {
namespace {

std::unique_ptr<OIIO::ImageInput> open_image(const std::filesystem::path& path) {
    require_regular_file(path);  // OIIO would block on a FIFO
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw_input_error(SourceLoc{path.string()}, "no such image file");
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string());
    if (!in) throw_input_error(SourceLoc{path.string()}, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 ||
        static_cast<long long>(spec.width) * spec.height > (1LL << 26))
        throw_input_error(SourceLoc{path.string()},
                          "image size out of range (expected up to 64 Mpixel)");
    return in;
}

// Reads channel `c` of an open image into every third float of `out` starting at `offset`.
void read_channel(OIIO::ImageInput& in, const std::filesystem::path& path, int c, int offset,
                  std::vector<float>& out) {
    const OIIO::ImageSpec& spec = in.spec();
    std::vector<float> plane(static_cast<std::size_t>(spec.width) * spec.height);
    if (!in.read_image(0, 0, c, c + 1, OIIO::TypeDesc::FLOAT, plane.data()))
        throw_input_error(SourceLoc{path.string()}, "cannot read image pixels: " + in.geterror());
    for (std::size_t i = 0; i < plane.size(); ++i) out[3 * i + offset] = plane[i];
}

}  // namespace

FloatImage read_beauty_rgb(const std::filesystem::path& path) {
    auto in = open_image(path);
    const OIIO::ImageSpec& spec = in->spec();
    FloatImage img{spec.width, spec.height, 3, {}};
    img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * 3);
    const char* names[3] = {"R", "G", "B"};
    for (int k = 0; k < 3; ++k) {
        const int c = spec.channelindex(names[k]);
        if (c < 0)
            throw_input_error(SourceLoc{path.string()},
                              std::string("no channel '") + names[k] +
                                  "' (expected the beauty channels R, G, B)");
        read_channel(*in, path, c, k, img.pixels);
    }
    return img;
}

FloatImage read_display_rgb(const std::filesystem::path& path) {
    auto in = open_image(path);
    const OIIO::ImageSpec& spec = in->spec();
    FloatImage img{spec.width, spec.height, 3, {}};
    img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * 3);
    // 1 or 2 channels: grey (+ alpha); 3 or more: R, G, B first.
    for (int k = 0; k < 3; ++k) read_channel(*in, path, spec.nchannels < 3 ? 0 : k, k, img.pixels);
    return img;
}

bool is_float_image_file(const std::filesystem::path& path) {
    auto in = open_image(path);
    return std::string(in->format_name()) == "openexr";
}

std::string image_string_attribute(const std::filesystem::path& path, const std::string& name) {
    auto in = open_image(path);
    return in->spec().get_string_attribute(name);
}

FloatImage to_display(const FloatImage& linear, const ViewTransform& view) {
    FloatImage out = linear;
    for (std::size_t i = 0; i + 2 < out.pixels.size(); i += 3) {
        const Vec3f d =
            view.apply(Vec3f(linear.pixels[i], linear.pixels[i + 1], linear.pixels[i + 2]));
        out.pixels[i] = d.x;
        out.pixels[i + 1] = d.y;
        out.pixels[i + 2] = d.z;
    }
    return out;
}

FloatImage srgb_to_linear_image(const FloatImage& display) {
    FloatImage out = display;
    for (float& v : out.pixels)
        v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
    return out;
}

void write_float_exr(const std::filesystem::path& path, const FloatImage& image,
                     const std::vector<std::string>& channel_names) {
    IAT_CHECK(static_cast<int>(channel_names.size()) == image.channels);
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    spec.channelnames = channel_names;
    spec.attribute("compression", "zip");
    spec.attribute("Software", "iamatree compare");
    detail::write_oiio_atomically(path, "openexr", spec, OIIO::TypeDesc::FLOAT,
                                  image.pixels.data());
}

}  // namespace iamatree::image
