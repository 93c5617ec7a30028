#pragma once
// The conditions of `iamatree compare SCENE --conditions …` (docs/COMPARE.md): which renderer
// draws each one, and the `iamatree render` arguments that make it.
#include <optional>
#include <string>
#include <vector>

namespace iamatree::app {

struct Condition {
    std::string label;     // as given, e.g. "path" or "path@seed=2"; also its directory name
    std::string renderer;  // "path" | "raster" (`character` is drawn by the raster renderer)
    // render.subjects for this condition's frames: "performers" for `character`, "trees" for
    // the tree conditions when `character` is listed too, "" = the scene as written.
    std::string subjects;
    bool compared = true;  // false for `character`: in the mosaics, not in the metrics
    std::optional<int> spp;
    std::optional<unsigned long long> seed;
};

// "raster,path", "path,path@seed=2", "path,path@spp=4@seed=9", "character,raster,path".
// `character` is the scene's [[performer]] stick figures alone (render.subjects = performers,
// raster renderer); `raster` and `character` need a render command that has --renderer
// (`renderer_option`). Throws input errors naming --conditions.
std::vector<Condition> parse_conditions(const std::string& list, bool renderer_option);

// The condition the others are measured against: `path` if listed, else the first compared
// one (never `character`).
std::size_t reference_condition(const std::vector<Condition>& conditions);

// True if this binary's `render` command takes --renderer (asked by running `render --help`).
bool render_has_renderer_option();

}  // namespace iamatree::app
