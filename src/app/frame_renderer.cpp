#include "app/frame_renderer.h"

#include <cstdio>
#include <optional>

#include "render/path/renderer.h"
#include "render/raster/renderer.h"

namespace iamatree::app {

struct FrameRenderer::Impl {
    std::optional<render::PathRenderer> path;
    std::optional<render::RasterRenderer> raster;
    render::RenderStats path_stats;
    render::RasterStats raster_stats;
    bool adaptive = false;  // render.noise_threshold > 0: the summary shows the mean spp
};

FrameRenderer::FrameRenderer(const scene::Scene& scene, bool aovs)
    : m_impl(std::make_unique<Impl>()) {
    if (scene.render.renderer == scene::RendererKind::Raster) {
        render::RasterOptions options = render::raster_options(scene.render);
        options.aovs = aovs;
        m_impl->raster.emplace(scene, options);
    } else {
        m_impl->path.emplace(scene);
    }
    m_impl->adaptive = scene.render.noise_threshold > 0.0;
}

FrameRenderer::~FrameRenderer() = default;

FrameRenderer::Frame FrameRenderer::render(const scene::FrameGeometry& geometry, int frame,
                                           image::Film& film,
                                           const std::function<void(double)>& progress) {
    Frame out;
    char line[160];
    if (m_impl->raster) {
        const render::RasterStats& rs = m_impl->raster_stats =
            m_impl->raster->render(geometry, frame, film);
        if (progress) progress(1.0);
        out.render_s = rs.render_s;
        std::snprintf(line, sizeof line, "raster %.1f ms (readback %.1f ms) | %zu triangles",
                      rs.render_s * 1e3, rs.readback_ms, rs.triangles);
        out.stats = {{"render_s", rs.render_s},
                     {"readback_ms", rs.readback_ms},
                     {"triangles", rs.triangles}};
    } else {
        const render::RenderStats& rs = m_impl->path_stats =
            m_impl->path->render(geometry, frame, film, progress);
        out.render_s = rs.render_s;
        std::snprintf(line, sizeof line, "%.2f Mrays/s | BVH build %.1f ms%s", rs.mrays_per_s,
                      rs.bvh_build_ms, rs.static_rebuilt ? " (static rebuilt)" : "");
        out.stats = {{"render_s", rs.render_s},
                     {"bvh_build_ms", rs.bvh_build_ms},
                     {"static_rebuilt", rs.static_rebuilt},
                     {"rays", rs.rays},
                     {"mrays_per_s", rs.mrays_per_s},
                     {"nonfinite_samples", rs.nonfinite_samples},
                     {"mean_spp", rs.mean_spp}};
        out.summary = line;
        if (m_impl->adaptive) {
            std::snprintf(line, sizeof line, " | adaptive: mean %.1f spp", rs.mean_spp);
            out.summary += line;
        }
        if (rs.nonfinite_samples)
            out.summary +=
                " | " + std::to_string(rs.nonfinite_samples) + " non-finite samples rejected";
        return out;
    }
    out.summary = line;
    return out;
}

image::ExrMetadata FrameRenderer::metadata(int frame) const {
    if (m_impl->raster) return m_impl->raster->metadata(frame, m_impl->raster_stats);
    return m_impl->path->metadata(frame, m_impl->path_stats);
}

nlohmann::json FrameRenderer::describe() const {
    if (m_impl->raster)
        return {{"renderer", "raster"},
                {"gl_renderer", m_impl->raster->gl_renderer()},
                {"gl_version", m_impl->raster->gl_version()}};
    return {{"renderer", "path"}, {"embree_config", m_impl->path->embree_config()}};
}

}  // namespace iamatree::app
