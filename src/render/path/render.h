#pragma once
// The tile loop: fixed 16×16 tiles over tbb::parallel_for, each pixel's samples accumulated in
// that pixel only, so the film is identical for any thread count or schedule.
#include <cstdint>
#include <functional>

#include "image/film.h"
#include "image/filter.h"
#include "scene/scene.h"

namespace iamatree::render {

class Camera;
class Integrator;
class ShadowCatcher;

inline constexpr int kTileSize = 16;

struct TileSettings {
    int width = 0, height = 0, spp = 1;  // of the film (the crop window's size when cropped)
    // The film's place in the full image (render.crop): its pixel (x, y) is the full image's
    // (x + x0, y + y0), whose camera ray and random streams it gets, so a crop has exactly the
    // full render's pixels. full_width 0 = the film is the full image.
    int x0 = 0, y0 = 0, full_width = 0;
    const ShadowCatcher* catcher = nullptr;  // transparent film; nullptr = opaque
    std::uint64_t seed = 0, frame_key = 0;
    image::Filter filter;
    int threads = 0;  // 0 = all available
    // Motion blur: each sample draws its shutter time (render/path/shutter.h); off = time 0.
    bool motion_blur = false;
    scene::ShutterCurve shutter_curve = scene::ShutterCurve::Box;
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
