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

inline constexpr int kTileSize = 16;

struct TileSettings {
    int width = 0, height = 0, spp = 1;
    std::uint64_t seed = 0, frame_key = 0;
    image::Filter filter;
    int threads = 0;  // 0 = all available
    // Motion blur: each sample draws its shutter time (render/path/shutter.h); off = time 0.
    bool motion_blur = false;
    scene::ShutterCurve shutter_curve = scene::ShutterCurve::Box;
};

struct TileStats {
    std::uint64_t rays = 0, nonfinite = 0;
};

TileStats render_tiles(const Integrator& integrator, const Camera& camera,
                       const TileSettings& settings, image::Film& film,
                       const std::function<void(double)>& progress);

}  // namespace iamatree::render
