#pragma once
// The renderer `iamatree render` draws with, picked by render.renderer ("path" | "raster";
// --renderer): one face for the frame loop of cmd_render.cpp, so the loop does not care which.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "image/exr_writer.h"
#include "image/film.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::app {

class FrameRenderer {
public:
    // Throws Error (bad option: exit 2; GL stack missing or not llvmpipe: exit 1). `aovs` =
    // false: the raster renderer skips its N/Z/albedo pass (nothing but a PNG/TIFF is written).
    explicit FrameRenderer(const scene::Scene& scene, bool aovs = true);
    ~FrameRenderer();

    struct Frame {
        double render_s = 0.0;
        std::string summary;   // e.g. "4.68 Mrays/s | BVH build 10.7 ms" for the log line
        nlohmann::json stats;  // renderer-specific per-frame statistics (--stats-json)
    };
    Frame render(const scene::FrameGeometry& geometry, int frame, image::Film& film,
                 const std::function<void(double fraction)>& progress);
    // EXR metadata of the last frame render() drew (renderer attribute included).
    image::ExrMetadata metadata(int frame) const;
    // Run-level facts for --stats-json: renderer name, Embree config or GL strings.
    nlohmann::json describe() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace iamatree::app
