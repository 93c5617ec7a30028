#include "app/render_frame.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/frame_status.h"
#include "image/display_image_writer.h"
#include "image/exr_writer.h"
#include "image/image_header.h"

namespace iamatree::app {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

FrameResult render_frame(const FrameContext& c, int f, image::Film& film) {
    const scene::Scene& scene = c.plan.scene;
    FrameResult r;
    r.frame = f;
    r.outputs = c.plan.outputs(f);
    scene::FrameGeometry geometry;
    if (c.plan.animation) geometry = c.plan.animation->frame_geometry(f);
    if (c.plan.performers) c.plan.performers->add_to(geometry, f);
    geometry.frame = f;
    if (c.plan.camera) geometry.camera = c.plan.camera->at(f, geometry);
    r.leaves = geometry.leaves.size();

    FrameProgress progress(c.progress, f, scene.render.spp, c.progress_interval_s);
    const auto t_frame = std::chrono::steady_clock::now();
    r.render = c.renderer.render(geometry, f, film,
                                 [&progress](double fraction) { progress.update(fraction); });
    progress.update(1.0);
    progress.finish();

    const auto t_write = std::chrono::steady_clock::now();
    const FrameOutputs& out = r.outputs;
    if (!out.exr.empty()) {
        image::ExrMetadata meta = c.renderer.metadata(f);
        meta.software = c.software;
        meta.extra.emplace_back("sceneFile", scene.file);
        meta.extra.emplace_back("viewTransform", c.view.describe());
        image::write_exr(film, out.exr, meta);
        std::printf("Saved: '%s'\n", out.exr.c_str());
    }
    image::DisplayImageOptions display;
    display.view = c.view;
    display.bit_depth = scene.render.bit_depth;
    display.alpha = scene.render.film == scene::FilmMode::Transparent;
    display.dpi = scene.render.dpi;
    display.software = c.software;
    display.content_hash = scene.hash;
    image::write_display_image(film, out.png, display);
    std::printf("Saved: '%s'\n", out.png.c_str());
    r.write_s = seconds_since(t_write);
    r.frame_s = seconds_since(t_frame);
    std::printf("Fra:%d | Time:%s (%.2f s) | %s | %zu leaves\n", f, format_hms(r.frame_s).c_str(),
                r.frame_s, r.render.summary.c_str(), r.leaves);
    std::fflush(stdout);
    return r;
}

bool frame_is_current(const RenderPlan& plan, const FrameOutputs& outputs) {
    return frame_status(outputs, plan.scene.hash).state == FrameState::Current;
}

}  // namespace iamatree::app
