// `iamatree export SCENE --frame N --format obj|embree-xml -o DIR`: one frame's geometry,
// camera and lights for other renderers (Blender, Embree's pathtracer tutorial). docs/CLI.md.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/cli_choice.h"
#include "app/commands.h"
#include "app/render_common.h"
#include "core/error.h"
#include "core/log.h"
#include "export/exporters.h"
#include "pipeline/scene_animation.h"
#include "scene/frame_range.h"
#include "scene/scene.h"
#include "scene/tessellate.h"

namespace fs = std::filesystem;

namespace iamatree::app {
namespace {

struct ExportOptions {
    std::string scene, output = "output/export", cache;
    exporter::ExportFormat format = exporter::ExportFormat::Obj;
    std::optional<int> frame;
    int sides = 12, segments = 16;
    std::vector<std::string> defines;
};

int run_export(const ExportOptions& o) {
    const std::string scene_path = o.scene.empty() ? default_scene_path() : o.scene;
    const scene::Scene scene = scene::load_scene(scene_path, o.defines);
    std::optional<pipeline::SceneAnimation> animation;
    if (!o.cache.empty())
        animation = pipeline::SceneAnimation::read_cache(o.cache);
    else if (!scene.trees.empty())
        animation = pipeline::SceneAnimation::simulate(scene.trees,
                                                       {scene.render.fps, scene.calibration_sets});
    const int frame_count = animation ? animation->frame_count() : 0;
    int frame = 0;
    if (o.frame)
        frame = *o.frame;
    else if (!scene.render.frames.empty())
        frame = scene::parse_frame_range(scene.render.frames).front();
    else
        frame = frame_count / 2;
    if (animation && (frame < 0 || frame >= frame_count))
        throw_input_error("", 0,
                          "--frame " + std::to_string(frame) +
                              ": outside the animation (frames 0-" +
                              std::to_string(frame_count - 1) + ")");
    scene::FrameGeometry geometry;
    if (animation) geometry = animation->frame_geometry(frame);
    geometry.frame = frame;

    scene::TessellationOptions t;
    t.sides = o.sides;
    t.segments_per_branch = o.segments;
    char stem[256];
    std::snprintf(stem, sizeof stem, "%s.%04d", fs::path(scene.file).stem().string().c_str(),
                  frame);
    using exporter::ExportFormat;
    const exporter::ExportResult r =
        o.format == ExportFormat::Obj
            ? exporter::export_obj(scene, geometry, t, o.output, stem)
            : exporter::export_embree_xml(scene, geometry, t, o.output, stem);
    std::printf("Saved: '%s' (%zu bark triangles, %zu leaves)\n",
                fs::absolute(r.main_file).string().c_str(), r.triangles, r.leaves);
    if (o.format == ExportFormat::EmbreeXml)
        std::printf(
            "Render it with: pathtracer -c %s\n",
            fs::absolute(fs::path(o.output) / (std::string(stem) + ".ecs")).string().c_str());
    return 0;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<ExportOptions>();
    CLI::App* sub = app.add_subcommand(
        "export",
        "Write one frame's geometry, camera and lights as OBJ (+mtl) or Embree XML (+ecs)");
    sub->add_option("scene", o->scene, "Scene file (TOML); default scenes/figure1.toml");
    sub->add_option("--frame", o->frame,
                    "Frame to export (default: the scene's first render frame)");
    add_choice_option(*sub, "--format", o->format,
                      "obj (Blender & co.) or embree-xml (Embree's pathtracer tutorial)");
    sub->add_option("-o,--output", o->output, "Output directory (default output/export)");
    sub->add_option("-D,--define", o->defines, "Override a scene value: -D camera.fov_deg=30");
    sub->add_option("--cache", o->cache, "Use a simulation cache instead of simulating");
    sub->add_option("--sides", o->sides, "Vertices around each tube ring (default 12)")
        ->check(CLI::Range(3, 256));
    sub->add_option("--segments", o->segments, "Rings along a branch minus one (default 16)")
        ->check(CLI::Range(1, 1024));
    sub->callback([o, &exit_code] { exit_code = run_export(*o); });
}

}  // namespace iamatree::app
