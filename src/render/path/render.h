#pragma once
// The tile loop: fixed 16×16 tiles over tbb::parallel_for, each pixel's samples accumulated in
// that pixel only, so the film is identical for any thread count or schedule.
#include <cstdint>
#include <functional>

#include "image/film.h"
#include "image/filter.h"

namespace iamatree::render {

class Camera;
class Integrator;

inline constexpr int kTileSize = 16;

struct TileSettings {
    int width = 0, height = 0, spp = 1;
    std::uint64_t seed = 0, frame_key = 0;
    image::Filter filter;
    int threads = 0;  // 0 = all available
    // Adaptive sampling (render/path/adaptive_sampling.h): 0 = off, every pixel takes spp
    // samples; else a pixel may stop at the end of any 8-sample camera packet from min_spp
    // (1..spp) on, once its error is below the threshold.
    float noise_threshold = 0.0f;
    int min_spp = 0;
};

struct TileStats {
    std::uint64_t rays = 0, nonfinite = 0;
    std::uint64_t samples = 0;  // camera samples traced (spp × pixels without adaptive sampling)
};

TileStats render_tiles(const Integrator& integrator, const Camera& camera,
                       const TileSettings& settings, image::Film& film,
                       const std::function<void(double)>& progress);

}  // namespace iamatree::render
