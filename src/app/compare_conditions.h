#pragma once
// The conditions of `iamatree compare SCENE --conditions …` (docs/COMPARE.md): which renderer
// draws each one, and the `iamatree render` arguments that make it.
#include <optional>
#include <string>
#include <vector>

namespace iamatree::app {

struct Condition {
    std::string label;     // as given, e.g. "path" or "path@seed=2"; also its directory name
    std::string renderer;  // "path" | "raster"
    std::optional<int> spp;
    std::optional<unsigned long long> seed;
};

// "raster,path", "path,path@seed=2", "path,path@spp=4@seed=9". `character` (the stick-figure
// performer) is rejected as not available yet; `raster` needs a render command that has
// --renderer (`renderer_option`). Throws input errors naming --conditions.
std::vector<Condition> parse_conditions(const std::string& list, bool renderer_option);

// The condition the others are measured against: `path` if listed, else the first.
std::size_t reference_condition(const std::vector<Condition>& conditions);

// True if this binary's `render` command takes --renderer (asked by running `render --help`).
bool render_has_renderer_option();

}  // namespace iamatree::app
