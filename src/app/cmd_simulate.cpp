// `iamatree simulate SCENE [-o CACHE] [--fps F] [--format binary|json]`: descriptors + mapping +
// simulation of every [[tree]] of a scene, written as a state cache (docs/CACHE.md). The frame
// rate is the scene's render.fps unless --fps is given, so `render --cache` gets the frames
// the scene asks for.
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/cli_choice.h"
#include "app/commands.h"
#include "app/cost_limits.h"
#include "app/render_common.h"
#include "core/error.h"
#include "core/log.h"
#include "pipeline/scene_animation.h"
#include "scene/scene.h"

namespace iamatree::app {

enum class CacheFormat { Binary, Json };
inline constexpr EnumName<CacheFormat> kCacheFormatNames[] = {{CacheFormat::Binary, "binary"},
                                                              {CacheFormat::Json, "json"}};
constexpr std::span<const EnumName<CacheFormat>> enum_names(CacheFormat) {
    return kCacheFormatNames;
}

namespace {

struct SimulateOptions {
    std::string scene;
    std::string output;
    std::optional<double> fps;
    CacheFormat format = CacheFormat::Binary;
    std::vector<std::string> defines;
    CostLimits limits;
};

int run_simulate(const SimulateOptions& o) {
    const scene::Scene scene = scene::load_scene(o.scene, o.defines);
    if (scene.trees.empty())
        throw_input_error(scene.file, 0, "no [[tree]] table (a scene needs at least one tree)");
    check_leaf_limit(scene, o.limits);
    const pipeline::AnimationOptions options =
        checked_animation_options(scene, o.fps.value_or(scene.render.fps), o.limits);
    pipeline::SceneAnimation anim = pipeline::SceneAnimation::simulate(scene.trees, options);
    // render --cache checks it (and the tree count and fps) against its scene.
    anim.set_animation_hash(versioned_hash(scene.animation_hash));
    const bool json = o.format == CacheFormat::Json;
    std::string out = o.output;
    if (out.empty())
        out = "output/" + std::filesystem::path(o.scene).stem().string() +
              (json ? ".cache.json" : ".cache");
    if (json)
        anim.write_cache_json(out);
    else
        anim.write_cache(out);
    inform("wrote " + out + " (" + std::to_string(anim.frame_count()) + " frames at " +
           std::to_string(anim.fps()) + " fps)");
    return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
    auto opts = std::make_shared<SimulateOptions>();
    auto* sub = app.add_subcommand(
        "simulate",
        "Run descriptors + mapping + simulation for a scene's trees and write the state cache");
    sub->add_option("scene", opts->scene, "Scene file (TOML, docs/SCENES.md)")->required();
    sub->add_option("-o,--output", opts->output, "Cache file (default output/<scene stem>.cache)");
    sub->add_option("--fps", opts->fps,
                    "Output frames per second (default: the scene's render.fps)")
        ->check(CLI::Range(0.001, 1000.0));
    add_choice_option(*sub, "--format", opts->format,
                      "binary (for render --cache) or json (for inspection)");
    sub->add_option("-D,--define", opts->defines,
                    "Override a scene value, e.g. -D tree[0].seed=7 (repeatable)");
    add_leaf_and_cache_limit_options(*sub, opts->limits);
    sub->callback([&exit_code, opts] { exit_code = run_simulate(*opts); });
}

}  // namespace iamatree::app
