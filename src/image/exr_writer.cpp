#include "image/exr_writer.h"

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <ctime>
#include <memory>

#include "core/error.h"
#include "core/hash.h"
#include "image/image_output_oiio.h"
#include "image/pixel_hash.h"

namespace iamatree::image {
namespace {
constexpr int kChannels = 12;

std::string source_date_time() {
    const char* e = std::getenv("SOURCE_DATE_EPOCH");
    if (!e || !*e) return "";
    char* end = nullptr;
    const long long t = std::strtoll(e, &end, 10);
    if (*end != '\0' || t < 0) return "";
    const std::time_t tt = static_cast<std::time_t>(t);
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &tm);
    return buf;
}
constexpr int kZChannel = 10;
}  // namespace

std::vector<std::string> exr_channel_names() {
    return {"R",        "G",   "B",   "A",   "albedo.R", "albedo.G",
            "albedo.B", "N.X", "N.Y", "N.Z", "Z",        "sampleCount"};
}

void write_exr(const Film& film, const std::filesystem::path& path, const ExrMetadata& md) {
    if (film.pixel_count() == 0) throw_internal_error("write_exr: empty film");
    OIIO::ImageSpec spec(film.width, film.height, kChannels, OIIO::TypeDesc::HALF);
    spec.channelnames = exr_channel_names();
    spec.channelformats.assign(kChannels, OIIO::TypeDesc::HALF);
    spec.channelformats[kZChannel] = OIIO::TypeDesc::FLOAT;  // measurement channels in float
    spec.channelformats[kZChannel + 1] = OIIO::TypeDesc::FLOAT;
    spec.alpha_channel = 3;
    spec.z_channel = kZChannel;
    spec.attribute("compression", "zip");
    spec.attribute("worldToCamera", OIIO::TypeMatrix44, &md.world_to_camera[0][0]);
    spec.attribute("worldToNDC", OIIO::TypeMatrix44, &md.world_to_ndc[0][0]);
    spec.attribute("samplesPerPixel", md.samples_per_pixel);
    spec.attribute("seed", std::to_string(md.seed));
    spec.attribute("frame", md.frame);
    spec.attribute("software", md.software);
    spec.attribute("embreeConfig", md.embree_config);
    spec.attribute("colorSpace", "lin_rec709_scene");
    spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8),
                   kRec709Chromaticities);
    if (md.dpi > 0.0) {
        spec.attribute("XResolution", static_cast<float>(md.dpi));
        spec.attribute("YResolution", static_cast<float>(md.dpi));
        spec.attribute("ResolutionUnit", "in");
    }
    // A crop window: the pixels are the data window, the full frame the display window.
    spec.x = film.origin_x;
    spec.y = film.origin_y;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = film.full_width;
    spec.full_height = film.full_height;
    for (const auto& [key, value] : md.extra) spec.attribute(key, value);
    // No wall clock in the file, so equal renders are equal files (docs/RENDERING.md): OIIO
    // stamps DateTime itself unless it is set; "" writes none. SOURCE_DATE_EPOCH (the
    // reproducible-builds convention) gives a fixed one.
    spec.attribute("DateTime", source_date_time());

    // Interleave the channels into one float buffer; OIIO converts to each channel's format.
    std::vector<float> pixels(film.pixel_count() * kChannels);
    for (std::size_t i = 0; i < film.pixel_count(); ++i) {
        float* p = &pixels[i * kChannels];
        const Vec4f& c = film.beauty[i];
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
        p[3] = c.a;
        p[4] = film.albedo[i].r;
        p[5] = film.albedo[i].g;
        p[6] = film.albedo[i].b;
        p[7] = film.normal[i].x;
        p[8] = film.normal[i].y;
        p[9] = film.normal[i].z;
        p[10] = film.depth[i];
        p[11] = film.sample_count[i];
    }
    std::vector<bool> half(kChannels);
    for (int c = 0; c < kChannels; ++c) half[c] = spec.channelformats[c] == OIIO::TypeDesc::HALF;
    spec.attribute("pixelHash",
                   hex16(pixel_hash(spec.channelnames, half, pixels.data(), film.pixel_count())));
    detail::write_oiio_atomically(path, "openexr", spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

}  // namespace iamatree::image
