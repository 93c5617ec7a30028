#include "app/cost_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "core/error.h"
#include "sim/cache.h"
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

void add_leaf_and_cache_limit_options(CLI::App& command, CostLimits& limits) {
    command
        .add_option("--max-leaves", limits.max_leaves,
                    "Refuse scenes that could keep more leaves alive (default 20000000)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--max-cache-gib", limits.max_cache_gib,
                    "Refuse animations whose cache (written, or kept in memory by render) could "
                    "exceed this, and --cache files above it (GiB, estimated before simulating; "
                    "default 2)")
        ->check(CLI::PositiveNumber);
}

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

namespace {
double cache_limit_bytes(const CostLimits& limits) {
    return limits.max_cache_gib * double(1ull << 30);
}
}  // namespace

void check_cache_limit(const scene::Scene& scene, const pipeline::AnimationPlan& plan,
                       const CostLimits& limits) {
    const auto bytes = static_cast<double>(
        sim::cache_size_bound(plan.trees, plan.frames, plan.births_bound, plan.shutter_instants));
    if (bytes <= cache_limit_bytes(limits)) return;
    throw_input_error(
        scene.file, 0,
        "the animation's cache (" + std::to_string(plan.trees) + " tree(s) × " +
            std::to_string(plan.frames) + " frames × " + std::to_string(sim::kCacheTreeStateBytes) +
            " bytes of tree state, + up to " + std::to_string(plan.births_bound) +
            " leaf births × " + std::to_string(sim::kCacheBirthBytes) + " bytes) could take " +
            gib(bytes) + " (expected at most " + gib(cache_limit_bytes(limits)) +
            ": fewer trees, shorter motions, a lower [tree.leaves] rate_max or --fps, or raise "
            "the limit with --max-cache-gib G)");
}

void check_cache_file_limit(const std::string& path, const CostLimits& limits) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || static_cast<double>(size) <= cache_limit_bytes(limits)) return;  // open() reports
    throw_input_error(path, 0,
                      "the cache is " + gib(static_cast<double>(size)) + " (expected at most " +
                          gib(cache_limit_bytes(limits)) +
                          ": raise the limit with --max-cache-gib G)");
}

double animation_shutter(const scene::Scene& scene) {
    return scene.render.renderer == scene::RendererKind::Path ? scene.camera.shutter : 0.0;
}

pipeline::AnimationOptions checked_animation_options(const scene::Scene& scene, double fps,
                                                     const CostLimits& limits) {
    pipeline::AnimationOptions options;
    options.fps = fps;
    options.calibration_sets = scene.calibration_sets;
    options.shutter = animation_shutter(scene);
    options.before_simulating = [&scene, limits](const pipeline::AnimationPlan& plan) {
        check_cache_limit(scene, plan, limits);
    };
    return options;
}

}  // namespace iamatree::app
