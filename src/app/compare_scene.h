#pragma once
// `iamatree compare SCENE --frames RANGE -o DIR`: renders each condition with this binary's
// `render` (reusing frames already rendered with a matching hash), then writes per frame a
// labelled side-by-side mosaic, a metrics CSV and a summary JSON (docs/COMPARE.md).
#include <optional>
#include <string>

namespace iamatree::app {

struct SceneCompareOptions {
    std::string scene, frames, output_dir;
    std::string conditions = "raster,path";
    std::string metrics = "psnr,ssim,flip,rmse";
    std::optional<int> spp;
    std::string res;
    std::string camera;  // --camera: passed to every condition's render
    double flip_ppd = 0.0;
};

// Prints a "Saved: PATH" line per file written on stdout; returns the exit code.
int run_scene_compare(const SceneCompareOptions& options);

}  // namespace iamatree::app
