#include "render/path/renderer.h"

#include <chrono>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "image/filter.h"
#include "render/path/adaptive_sampling.h"
#include "render/path/camera.h"
#include "render/path/device.h"
#include "render/path/frame_scene.h"
#include "render/path/integrator.h"
#include "render/path/lights.h"
#include "render/path/materials.h"
#include "render/path/render.h"
#include "render/path/shadow_catcher.h"

namespace iamatree::render {

struct PathRenderer::Impl {
    scene::Scene scene;          // scene.camera: the camera of the frame being (or last) drawn
    scene::Camera still_camera;  // the scene's own, for frames without FrameGeometry::camera
    RendererOptions options;
    Device device;
    MaterialTable materials;
    Sun sun;
    Sky sky;
    image::Filter filter;
    FrameScene frame_scene;

    Impl(const scene::Scene& s, const RendererOptions& o)
        : scene(s),
          still_camera(s.camera),
          options(o),
          device(o.embree_config),
          materials(build_material_table(s)),
          sun(s.sun),
          sky(s.sky, s.ground.enabled),
          frame_scene(device, materials.masks) {
        const auto& r = s.render;
        if (r.width <= 0 || r.height <= 0 || r.width > 16384 || r.height > 16384)
            throw_input_error(SourceLoc{s.file},
                              "render resolution out of range (expected 1..16384)");
        if (r.spp <= 0) throw_input_error(SourceLoc{s.file}, "render.spp must be >= 1");
        if (r.max_depth <= 0) throw_input_error(SourceLoc{s.file}, "render.max_depth must be >= 1");
        if (!(r.noise_threshold >= 0.0 && r.noise_threshold <= 1.0))
            throw_input_error(SourceLoc{s.file},
                              "render.noise_threshold out of range (expected 0..1, 0 = off)");
        if (r.min_spp < 0 || r.min_spp > r.spp)
            throw_input_error(SourceLoc{s.file},
                              "render.min_spp out of range (expected 0..render.spp, 0 = auto)");
        filter.kind = r.filter;
        filter.radius = static_cast<float>(r.filter_radius_px);
        if (!(filter.radius >= 0.5f && filter.radius <= 4.0f))
            throw_input_error(SourceLoc{s.file},
                              "render.filter_radius_px out of range (expected 0.5..4)");
        Camera probe(s.camera, r.width, r.height);  // validates the camera now, not at frame 1
        (void)probe;
    }
};

PathRenderer::PathRenderer(const scene::Scene& scene, const RendererOptions& options)
    : m_impl(std::make_unique<Impl>(scene, options)) {}

PathRenderer::~PathRenderer() = default;

const std::string& PathRenderer::embree_config() const { return m_impl->device.config(); }

RenderStats PathRenderer::render(const scene::FrameGeometry& geometry, int frame, image::Film& film,
                                 const std::function<void(double)>& progress) {
    Impl& im = *m_impl;
    const auto& r = im.scene.render;
    for (const auto& leaf : geometry.leaves)
        if (leaf.tree < 0) throw_internal_error("leaf with a negative tree index");
    im.scene.camera = geometry.camera.value_or(im.still_camera);  // a moving camera's frame
    const Camera camera(im.scene.camera, r.width, r.height);
    RenderStats stats;
    const FrameScene::BuildTimes bt = im.frame_scene.update(
        geometry, im.scene.camera, im.materials.parts, static_cast<float>(im.scene.ground.height),
        im.scene.ground.enabled ? static_cast<float>(im.scene.ground.size) : 0.0f);
    stats.bvh_build_ms = bt.build_ms;
    stats.static_rebuilt = bt.static_rebuilt;

    const scene::PixelWindow crop = scene::crop_pixels(r.crop, r.width, r.height);
    film.reset(crop.width(), crop.height());
    film.set_window(crop.x0, crop.y0, r.width, r.height);
    IntegratorSettings is;
    is.max_depth = r.max_depth;
    is.light_sampling = im.options.light_sampling;
    is.indirect_clamp = static_cast<float>(im.options.indirect_clamp);
    is.sky_nee = im.options.sky_sampling == SkySampling::Nee ||
                 (im.options.sky_sampling == SkySampling::Auto && im.sky.is_environment());
    const Integrator integrator(im.frame_scene, im.sun, im.sky, im.materials.params, is);
    // Transparent film: camera samples that see the sky or the ground go to the shadow catcher.
    std::optional<ShadowCatcher> catcher;
    if (r.film == scene::FilmMode::Transparent) catcher.emplace(im.frame_scene, im.sun, im.sky);
    TileSettings ts;
    ts.width = crop.width();
    ts.height = crop.height();
    ts.x0 = crop.x0;
    ts.y0 = crop.y0;
    ts.full_width = r.width;
    ts.catcher = catcher ? &*catcher : nullptr;
    ts.spp = r.spp;
    ts.seed = r.seed;
    ts.frame_key = r.lock_seed ? 0u : static_cast<std::uint64_t>(static_cast<std::int64_t>(frame));
    ts.filter = im.filter;
    ts.threads = r.threads;
    ts.motion_blur = geometry.motion_blurred();
    ts.shutter_curve = im.scene.camera.shutter_curve;
    ts.noise_threshold = static_cast<float>(r.noise_threshold);
    ts.min_spp = resolve_min_spp(r.min_spp, r.spp);

    const auto t0 = std::chrono::steady_clock::now();
    const TileStats tiles = render_tiles(integrator, camera, ts, film, progress);
    stats.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.rays = tiles.rays;
    stats.nonfinite_samples = tiles.nonfinite;
    stats.samples = tiles.samples;
    stats.mean_spp = static_cast<double>(tiles.samples) / (static_cast<double>(r.width) * r.height);
    stats.mrays_per_s =
        stats.render_s > 0.0 ? static_cast<double>(stats.rays) / stats.render_s * 1e-6 : 0.0;
    return stats;
}

image::ExrMetadata PathRenderer::metadata(int frame, const RenderStats& stats) const {
    const auto& r = m_impl->scene.render;
    const Camera camera(m_impl->scene.camera, r.width, r.height);
    image::ExrMetadata md;
    md.world_to_camera = camera.world_to_camera();
    md.world_to_ndc = camera.world_to_ndc();
    md.samples_per_pixel = r.spp;
    md.seed = r.seed;
    md.frame = frame;
    md.embree_config = m_impl->device.config();
    md.dpi = r.dpi;
    md.extra.emplace_back("renderer", "path");
    md.extra.emplace_back("filter", std::string(enum_name(r.filter)));
    if (r.film != scene::FilmMode::Opaque)
        md.extra.emplace_back("film", std::string(enum_name(r.film)));
    if (r.noise_threshold > 0.0) {  // spp above is then the maximum
        md.extra.emplace_back("noiseThreshold", std::to_string(r.noise_threshold));
        md.extra.emplace_back("minSpp", std::to_string(resolve_min_spp(r.min_spp, r.spp)));
        md.extra.emplace_back("meanSpp", std::to_string(stats.mean_spp));
    }
    if (!m_impl->scene.hash.empty()) md.extra.emplace_back("contentHash", m_impl->scene.hash);
    return md;
}

}  // namespace iamatree::render
