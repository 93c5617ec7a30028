// `iamatree simulate SCENE [-o CACHE] [--fps 25] [--format binary|json]`: descriptors + mapping +
// simulation of every [[tree]] of a scene, written as a state cache (docs/CACHE.md).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/log.h"
#include "pipeline/scene_animation.h"
#include "pipeline/scene_trees.h"

namespace iamatree::app {

namespace {
struct SimulateOptions {
    std::string scene;
    std::string output;
    double fps = 25.0;
    std::string format = "binary";
    std::vector<std::string> defines;
};

int run_simulate(const SimulateOptions& o) {
    const auto trees = pipeline::load_scene_trees(o.scene, o.defines);
    pipeline::AnimationOptions options;
    options.fps = o.fps;
    const pipeline::SceneAnimation anim = pipeline::SceneAnimation::simulate(trees, options);
    std::string out = o.output;
    if (out.empty())
        out = "output/" + std::filesystem::path(o.scene).stem().string() +
              (o.format == "json" ? ".cache.json" : ".cache");
    if (o.format == "json")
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
    sub->add_option("--fps", opts->fps, "Output frames per second")
        ->check(CLI::Range(0.001, 1000.0));
    sub->add_option("--format", opts->format,
                    "Cache format: binary (for render) or json (for inspection)")
        ->check(CLI::IsMember({"binary", "json"}));
    sub->add_option("-D,--define", opts->defines,
                    "Override a scene value, e.g. -D tree[0].seed=7 (repeatable)");
    sub->callback([&exit_code, opts] { exit_code = run_simulate(*opts); });
}

}  // namespace iamatree::app
