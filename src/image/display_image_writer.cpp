#include "image/display_image_writer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "core/strings.h"
#include "image/image_output_oiio.h"
#include "image/tiff_description.h"

namespace iamatree::image {
namespace {

std::string format_of(const std::filesystem::path& path) {
    const std::string ext = lower(path.extension().string());
    if (ext == ".png") return "png";
    if (ext == ".tif" || ext == ".tiff") return "tiff";
    throw_input_error(path.string(), 0,
                      "unsupported display image format '" + ext + "' (expected " +
                          display_image_extensions() + ")");
}

template <class T>
T quantise(float v, float max) {
    return static_cast<T>(std::lround(std::clamp(v, 0.0f, 1.0f) * max));
}

// Display values of every pixel, `channels` (3 or 4) per pixel, quantised to T.
template <class T>
std::vector<T> encode(const Film& film, const ViewTransform& view, bool alpha) {
    const float max = static_cast<float>((1u << (8 * sizeof(T))) - 1u);
    const int channels = alpha ? 4 : 3;
    std::vector<T> out(film.pixel_count() * static_cast<std::size_t>(channels));
    for (std::size_t i = 0; i < film.pixel_count(); ++i) {
        const Vec4f& c = film.beauty[i];
        Vec3f rgb(c.r, c.g, c.b);
        if (alpha) rgb = c.a > 0.0f ? rgb / c.a : Vec3f(0.0f);  // straight alpha for display
        const Vec3f d = view.apply(rgb);
        T* p = &out[i * static_cast<std::size_t>(channels)];
        for (int k = 0; k < 3; ++k) p[k] = quantise<T>(d[k], max);
        if (alpha) p[3] = quantise<T>(c.a, max);
    }
    return out;
}

}  // namespace

const char* display_image_extensions() { return ".png, .tif, .tiff"; }

void write_display_image(const Film& film, const std::filesystem::path& path,
                         const DisplayImageOptions& o) {
    if (film.pixel_count() == 0) throw_internal_error("write_display_image: empty film");
    if (o.bit_depth != 8 && o.bit_depth != 16)
        throw_internal_error("write_display_image: bit depth must be 8 or 16");
    const std::string format = format_of(path);
    const int channels = o.alpha ? 4 : 3;
    const OIIO::TypeDesc type = o.bit_depth == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(film.width, film.height, channels, type);
    if (o.alpha) spec.alpha_channel = 3;
    spec.attribute("Software", o.software);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("viewTransform", o.view.describe());
    if (!o.content_hash.empty()) spec.attribute("contentHash", o.content_hash);
    if (o.alpha) spec.attribute("oiio:UnassociatedAlpha", 1);
    if (format == "tiff") {
        spec.attribute("compression", "zip");
        // OIIO's TIFF writer drops attributes it does not know: keep ours in ImageDescription.
        std::vector<std::pair<std::string, std::string>> kept{{"viewTransform", o.view.describe()}};
        if (!o.content_hash.empty()) kept.emplace_back("contentHash", o.content_hash);
        spec.attribute("ImageDescription", attributes_description(kept));
    }
    if (o.dpi > 0.0) {
        spec.attribute("XResolution", static_cast<float>(o.dpi));
        spec.attribute("YResolution", static_cast<float>(o.dpi));
        spec.attribute("ResolutionUnit", "in");
    }
    if (o.bit_depth == 16) {
        const std::vector<std::uint16_t> px = encode<std::uint16_t>(film, o.view, o.alpha);
        detail::write_oiio_atomically(path, format, spec, type, px.data());
    } else {
        const std::vector<std::uint8_t> px = encode<std::uint8_t>(film, o.view, o.alpha);
        detail::write_oiio_atomically(path, format, spec, type, px.data());
    }
}

}  // namespace iamatree::image
