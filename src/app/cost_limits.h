#pragma once
// Cost checked before the work starts (issue #14): the film a render allocates and the leaves a
// simulation keeps alive are estimated from the scene alone, so a scene that would run out of
// memory after minutes of simulation is refused at once, with the scene keys that cause it and
// the option that raises the limit. The motion's duration is checked by the analysis itself
// (descriptors/analysis_limits.h, `--max-duration`).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "pipeline/scene_animation.h"
#include "scene/scene.h"

namespace iamatree::app {

struct CostLimits {
    double max_film_gib = 4.0;              // --max-film-gib
    std::uint64_t max_leaves = 20'000'000;  // --max-leaves: live leaves over all trees
    // --max-cache-gib: one limit for the cache simulate writes, the one render/export --cache
    // read, and the same records an in-process render keeps in memory.
    double max_cache_gib = 2.0;
};

// --max-leaves and --max-cache-gib (simulate and render).
void add_leaf_and_cache_limit_options(CLI::App& command, CostLimits& limits);

// Bytes of the film and its output copy per pixel: beauty RGBA, albedo and normal (3 floats
// each), depth and sample count (image/film.h: 48 bytes), twice.
inline constexpr std::uint64_t kFilmBytesPerPixel = 2 * (4 + 3 + 3 + 1 + 1) * sizeof(float);

// render.width × render.height × kFilmBytesPerPixel.
std::uint64_t film_bytes(const scene::Scene& scene);

// Upper bound of the leaves alive at once: per tree, every branch tip emits at most rate_max
// leaves/s, each living at most lifetime_s (or, when 0, until the ground: at most
// sim::kMaxLeafLifetimeS).
std::uint64_t peak_leaf_bound(const scene::Scene& scene);

// Throw a located input error (exit 2) when the estimate exceeds the limit.
void check_film_limit(const scene::Scene& scene, const CostLimits& limits);
void check_leaf_limit(const scene::Scene& scene, const CostLimits& limits);

// The camera.shutter a simulation records motion-blur states for: the scene's, for the path
// tracer (the raster renderer draws sharp frames, so its animation needs none).
double animation_shutter(const scene::Scene& scene);

// The cache's size bound from the plan (trees × frames × tree-state record + births bound ×
// birth record, sim/cache.h cache_size_bound), known after the analysis and before the first
// simulation step; a located error naming --max-cache-gib above the limit.
void check_cache_limit(const scene::Scene& scene, const pipeline::AnimationPlan& plan,
                       const CostLimits& limits);
// A cache file larger than the limit is refused before it is opened.
void check_cache_file_limit(const std::string& path, const CostLimits& limits);
// AnimationOptions for `scene` at `fps` with check_cache_limit as the pre-simulation hook.
pipeline::AnimationOptions checked_animation_options(const scene::Scene& scene, double fps,
                                                     const CostLimits& limits);

}  // namespace iamatree::app
