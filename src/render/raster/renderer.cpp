#include "render/raster/renderer.h"

#include <chrono>
#include <cstdlib>

#include "core/error.h"
#include "render/raster/gl_context.h"
#include "render/raster/gl_frame.h"
#include "render/raster/raster_scene.h"
#include "scene/camera_projection.h"

namespace iamatree::render {
namespace {

RasterOptions validated(const RasterOptions& o, const std::string& file) {
    if (o.msaa != 1 && o.msaa != 2 && o.msaa != 4 && o.msaa != 8)
        throw_input_error(SourceLoc{file},
                          "render.msaa = " + std::to_string(o.msaa) + " (expected 1, 2, 4 or 8)");
    if (o.shadow_map != 0 && (o.shadow_map < 64 || o.shadow_map > 8192))
        throw_input_error(SourceLoc{file}, "render.shadow_map = " + std::to_string(o.shadow_map) +
                                               " (expected 0 = off, or 64..8192 texels)");
    return o;
}

// The environment is read by llvmpipe when the context is created: the thread count
// (render.threads > 0 -> LP_NUM_THREADS, unless the user set it) and, for the pin, the driver.
gl::Context make_context(const RasterOptions& o, int threads) {
    const bool pin = o.gl_device == scene::GlDevice::Llvmpipe;
    if (pin) gl::pin_llvmpipe_environment();
    if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
    return gl::Context(o.backend == scene::GlBackend::Egl ? gl::Backend::Egl : gl::Backend::OsMesa,
                       pin);
}

}  // namespace

RasterOptions raster_options(const scene::RenderSettings& s) {
    RasterOptions o;
    o.backend = s.gl_backend;
    o.gl_device = s.gl_device;
    o.msaa = s.msaa;
    o.shadow_map = s.shadow_map;
    return o;
}

struct RasterRenderer::Impl {
    scene::Scene scene;          // scene.camera: the camera of the frame being (or last) drawn
    scene::Camera still_camera;  // the scene's own, for frames without FrameGeometry::camera
    RasterOptions options;
    raster::RasterMaterials materials;
    raster::Lights lights;
    gl::Context context;
    raster::GlFrame frame;

    Impl(const scene::Scene& s, const RasterOptions& o)
        : scene(s),
          still_camera(s.camera),
          options(validated(o, s.file)),
          materials(raster::raster_materials(s)),
          lights(raster::raster_lights(s)),
          context(make_context(options, s.render.threads)),
          frame(context.api(),
                {s.render.width, s.render.height, options.msaa, options.shadow_map, options.aovs},
                materials) {
        scene::camera_frame(s.camera);  // validates the camera now, not at frame 1
    }
};

RasterRenderer::RasterRenderer(const scene::Scene& scene, const RasterOptions& options)
    : m_impl(std::make_unique<Impl>(scene, options)) {}

RasterRenderer::~RasterRenderer() = default;

const std::string& RasterRenderer::gl_renderer() const { return m_impl->context.renderer(); }
const std::string& RasterRenderer::gl_version() const { return m_impl->context.version(); }

RasterStats RasterRenderer::render(const scene::FrameGeometry& geometry, int /*frame*/,
                                   image::Film& film) {
    Impl& im = *m_impl;
    im.scene.camera = geometry.camera.value_or(im.still_camera);  // a moving camera's frame
    const auto t0 = std::chrono::steady_clock::now();
    im.context.make_current();
    const raster::RasterMesh mesh = raster::raster_mesh(im.scene, geometry, im.materials);
    const raster::RasterLeaves leaves = raster::raster_leaves(im.scene, geometry, im.materials);
    const raster::FrameTimes times = im.frame.draw(im.scene, im.lights, mesh, leaves, film);
    RasterStats stats;
    stats.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats.readback_ms = times.readback_ms;
    stats.triangles = mesh.indices.size() / 3;
    stats.leaves = leaves.instances.size();
    return stats;
}

image::ExrMetadata RasterRenderer::metadata(int frame, const RasterStats& stats) const {
    const scene::Scene& s = m_impl->scene;
    image::ExrMetadata md;
    md.world_to_camera = scene::world_to_camera(s.camera);
    md.world_to_ndc = scene::world_to_ndc(s.camera, s.render.width, s.render.height);
    md.samples_per_pixel = m_impl->options.msaa;
    md.seed = s.render.seed;
    md.frame = frame;
    md.extra.emplace_back("renderer", "raster");
    md.extra.emplace_back("glRenderer", m_impl->context.renderer());
    md.extra.emplace_back("glVersion", m_impl->context.version());
    md.extra.emplace_back("glBackend", std::string(enum_name(m_impl->options.backend)));
    md.extra.emplace_back("glDevice", std::string(enum_name(m_impl->options.gl_device)));
    md.extra.emplace_back("msaa", std::to_string(m_impl->options.msaa));
    md.extra.emplace_back("shadowMap", std::to_string(m_impl->options.shadow_map));
    const char* threads = std::getenv("LP_NUM_THREADS");
    md.extra.emplace_back("llvmpipeThreads", threads ? threads : "default");
    if (!s.hash.empty()) md.extra.emplace_back("contentHash", s.hash);
    return md;
}

}  // namespace iamatree::render
