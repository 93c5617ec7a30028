#pragma once
// The raster renderer's public face: the paper's real-time OpenGL look, offscreen (no window, no
// display), from the same scene description and FrameGeometry as render::PathRenderer. OpenGL,
// EGL and OSMesa stay behind this header (pimpl): app/ never sees a GL type. The GL libraries
// are opened at run time, so a machine without them gets an iamatree error, not a loader
// failure. Determinism and options: docs/RENDERING.md, "Raster renderer".
#include <memory>
#include <string>

#include "image/exr_writer.h"
#include "image/film.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::render {

// How the GL context is made. Defaults come from the scene's [render] table
// (render.gl_backend, render.gl_device, render.msaa, render.shadow_map).
struct RasterOptions {
    scene::GlBackend backend = scene::GlBackend::Egl;       // Egl: EGL_MESA_platform_surfaceless
    scene::GlDevice gl_device = scene::GlDevice::Llvmpipe;  // pin Mesa's CPU rasterizer, or any
    int msaa = 4;           // samples per pixel of the colour buffers (1, 2, 4, 8)
    int shadow_map = 2048;  // sun shadow map edge in texels; 0 = no shadows
    // Draw the N, Z and albedo AOVs (a second, single-sampled pass). Off when only a PNG/TIFF
    // is written: the film's AOVs are then "nothing hit" (Z = +inf, N = albedo = 0).
    bool aovs = true;
};

// Options from the scene (render.gl_backend, render.gl_device, render.msaa, render.shadow_map).
RasterOptions raster_options(const scene::RenderSettings& settings);

struct RasterStats {
    double render_s = 0.0;      // upload + draw + resolve + readback, wall time
    double readback_ms = 0.0;   // resolve blits + glReadPixels
    std::size_t triangles = 0;  // bark + ground triangles drawn (leaves not counted)
    std::size_t leaves = 0;
};

class RasterRenderer {
public:
    // Creates the GL context (pinning llvmpipe unless gl_device = "any"), compiles the shaders
    // and uploads the leaf masks. Throws Error: input (exit 2) for a bad option or scene value,
    // internal (exit 1) for a missing or unusable GL stack, naming the fix.
    RasterRenderer(const scene::Scene& scene, const RasterOptions& options);
    ~RasterRenderer();
    RasterRenderer(const RasterRenderer&) = delete;
    RasterRenderer& operator=(const RasterRenderer&) = delete;

    // Draws one frame into `film` (resized to render.width × height): beauty RGBA (A = coverage
    // of the MSAA samples), Z (view-axis depth, +inf on the sky), N (world normal facing the
    // camera) and albedo; sample_count holds the MSAA sample count.
    RasterStats render(const scene::FrameGeometry& geometry, int frame, image::Film& film);

    // EXR metadata: the same worldToCamera / worldToNDC as the path tracer, renderer = "raster",
    // GL_RENDERER / GL_VERSION, backend, device pin, MSAA and shadow-map size.
    image::ExrMetadata metadata(int frame, const RasterStats& stats) const;

    const std::string& gl_renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    const std::string& gl_version() const;   // GL_VERSION

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace iamatree::render
