#pragma once
// Multi-channel OpenEXR output of a Film (layout in docs/RENDERING.md):
//   R,G,B,A                  half   beauty (scene-linear Rec.709), A = coverage (opaque film) or
//                                   alpha with premultiplied colour (transparent film)
//   albedo.R/G/B, N.X/Y/Z    half   first-hit reflectance and world normal
//   Z, sampleCount           float  view-axis depth [m], accepted samples per pixel
// Tagged with the Rec.709/sRGB `chromaticities` (D65 white); a cropped film (Film::cropped) gets
// its data window inside the full image's display window. ZIP compression; written to a temporary
// name and renamed (core/atomic_file.h).
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/math.h"
#include "image/film.h"

namespace iamatree::image {

struct ExrMetadata {
    // OpenEXR standard attributes (m44f). GLM's column-major memory of a column-vector matrix
    // is exactly Imath's row-major memory of the row-vector matrix, so they are stored as is.
    Mat4f world_to_camera{1.0f};  // camera looks down -Z, +Y up (OpenGL / OpenEXR convention)
    Mat4f world_to_ndc{1.0f};     // projection · view; NDC in [-1, 1]
    int samples_per_pixel = 0;
    std::uint64_t seed = 0;  // written as a decimal string (EXR has no 64-bit integers)
    int frame = 0;
    std::string software;  // "iamatree <version> <git sha>"
    std::string
        embree_config;  // rtcNewDevice config string, pins the ISA (written as embreeConfig)
    double dpi = 0.0;   // > 0: the xDensity attribute (pixels per inch)
    std::vector<std::pair<std::string, std::string>> extra;  // more string attributes
};

void write_exr(const Film& film, const std::filesystem::path& path, const ExrMetadata& metadata);

// Rec.709 / sRGB primaries and D65 white as CIE xy: R, G, B, white (the EXR chromaticities).
inline constexpr float kRec709Chromaticities[8] = {0.64f, 0.33f, 0.30f,   0.60f,
                                                   0.15f, 0.06f, 0.3127f, 0.3290f};

// The channel names write_exr produces, in order.
std::vector<std::string> exr_channel_names();

}  // namespace iamatree::image
