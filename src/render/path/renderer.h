#pragma once
// The path tracer's public face. It sees only the scene description and one frame's geometry.
// Embree, TBB and everything else stay behind this header (pimpl), so app/ never includes them.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "image/exr_writer.h"
#include "image/film.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::render {

struct RenderStats {
    double render_s = 0.0;  // wall time of the tile loop
    double bvh_build_ms =
        0.0;  // curve geometry (when re-created) + leaf quads + the scene commit, this frame
    bool static_rebuilt = false;  // trunks/branches/ground changed since the last frame
    std::uint64_t rays = 0;       // closest-hit + shadow rays
    double mrays_per_s = 0.0;
    std::uint64_t nonfinite_samples = 0;  // samples rejected (NaN/inf radiance), never in the film
    std::uint64_t samples = 0;  // camera samples traced (fewer than spp × pixels when adaptive)
    double mean_spp = 0.0;      // samples / pixels
};

// How light sources are sampled; Mis is the default, the others exist for tests and studies.
enum class LightSampling { Mis, NeeOnly, BsdfOnly };

// Does the sky get its own next-event shadow ray at every vertex (combined with BSDF sampling by
// MIS), or do BSDF-sampled rays alone find it? Auto: NEE for environment maps, which can hold
// small bright sources (a window, a low sun); BSDF sampling for the constant and gradient skies,
// where cosine-weighted BSDF sampling is already near the ideal density, so the extra shadow
// ray costs more time than it removes noise (docs/PERFORMANCE.md, "Path tracer").
enum class SkySampling { Auto, Nee, Bsdf };

// Knobs that are not part of the scene file (tests and benchmarks set them).
struct RendererOptions {
    LightSampling light_sampling = LightSampling::Mis;
    SkySampling sky_sampling = SkySampling::Auto;
    double indirect_clamp =
        0.0;  // max radiance of a path's contribution after its first bounce; 0 = off
    std::string embree_config = "max_isa=avx2";  // extra tokens are appended, never replace the pin
};

class PathRenderer {  // holds the Embree device and the frame scene (curves re-created only on
                      // change) across frames
public:
    // Validates the scene's rendering half (materials resolvable, environment readable…);
    // throws Error.
    explicit PathRenderer(const scene::Scene& scene, const RendererOptions& options = {});
    ~PathRenderer();
    PathRenderer(const PathRenderer&) = delete;
    PathRenderer& operator=(const PathRenderer&) = delete;

    // Renders one frame into `film` (resized to scene.render width × height), with
    // scene.render spp/seed/max_depth/filter/threads. `progress` gets the finished fraction after
    // every tile, called from worker threads one at a time (never concurrently).
    RenderStats render(const scene::FrameGeometry& geometry, int frame, image::Film& film,
                       const std::function<void(double fraction)>& progress = {});

    // EXR metadata the renderer knows (matrices, spp, seed, frame, Embree config, render time);
    // the caller adds software.
    image::ExrMetadata metadata(int frame, const RenderStats& stats) const;

    const std::string& embree_config() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace iamatree::render
