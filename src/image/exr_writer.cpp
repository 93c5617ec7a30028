#include "image/exr_writer.h"

#include <OpenImageIO/imageio.h>

#include <memory>

#include "core/error.h"
#include "image/image_output_oiio.h"

namespace iamatree::image {
namespace {
constexpr int kChannels = 12;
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
    spec.attribute("renderTimeSeconds", static_cast<float>(md.render_time_s));
    spec.attribute("seed", std::to_string(md.seed));
    spec.attribute("frame", md.frame);
    spec.attribute("software", md.software);
    spec.attribute("commandLine", md.command_line);
    spec.attribute("embreeConfig", md.embree_config);
    spec.attribute("colorSpace", "lin_rec709_scene");
    for (const auto& [key, value] : md.extra) spec.attribute(key, value);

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
    detail::write_oiio_atomically(path, "openexr", spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

}  // namespace iamatree::image
