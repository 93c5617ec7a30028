#include "app/cost_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "sim/leaves.h"

namespace iamatree::app {
namespace {

double leaf_lifetime_bound_s(const scene::TreeSpec& t) {
    return t.leaves.lifetime_s > 0.0 ? std::min(t.leaves.lifetime_s, sim::kMaxLeafLifetimeS)
                                     : sim::kMaxLeafLifetimeS;
}

double tree_leaf_bound(const scene::TreeSpec& t) {
    return t.leaves.rate_max * static_cast<double>(t.branches.size()) * leaf_lifetime_bound_s(t);
}

std::string gib(double bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f GiB", bytes / double(1ull << 30));
    return buf;
}

}  // namespace

std::uint64_t film_bytes(const scene::Scene& scene) {
    return static_cast<std::uint64_t>(scene.render.width) *
           static_cast<std::uint64_t>(scene.render.height) * kFilmBytesPerPixel;
}

std::uint64_t peak_leaf_bound(const scene::Scene& scene) {
    double total = 0.0;
    for (const scene::TreeSpec& t : scene.trees) total += std::ceil(tree_leaf_bound(t));
    return static_cast<std::uint64_t>(total);
}

void check_film_limit(const scene::Scene& scene, const CostLimits& limits) {
    const double bytes = static_cast<double>(film_bytes(scene));
    if (bytes <= limits.max_film_gib * double(1ull << 30)) return;
    throw_input_error(
        scene.file, 0,
        "render.width × render.height = " + std::to_string(scene.render.width) + " × " +
            std::to_string(scene.render.height) + " needs about " + gib(bytes) + " of film (" +
            std::to_string(kFilmBytesPerPixel) + " bytes per pixel) (expected at most " +
            gib(limits.max_film_gib * (1ull << 30)) +
            ": lower render.width/height or --res, or raise the limit with --max-film-gib G)");
}

void check_leaf_limit(const scene::Scene& scene, const CostLimits& limits) {
    const std::uint64_t bound = peak_leaf_bound(scene);
    if (bound <= limits.max_leaves) return;
    // Locate the message at the tree that contributes most.
    const auto worst = std::max_element(
        scene.trees.begin(), scene.trees.end(),
        [](const auto& a, const auto& b) { return tree_leaf_bound(a) < tree_leaf_bound(b); });
    char per_tree[160];
    std::snprintf(per_tree, sizeof per_tree,
                  "tree '%s': %zu branch tips × rate_max %g leaves/s × lifetime up to %g s",
                  worst->name.c_str(), worst->branches.size(), worst->leaves.rate_max,
                  leaf_lifetime_bound_s(*worst));
    throw_input_error(scene.file, worst->source_line,
                      "up to " + std::to_string(bound) + " live leaves over " +
                          std::to_string(scene.trees.size()) + " tree(s) (" + per_tree +
                          ") (expected at most " + std::to_string(limits.max_leaves) +
                          ": lower [tree.leaves] rate_max or lifetime_s, or raise the limit "
                          "with --max-leaves N)");
}

}  // namespace iamatree::app
