#pragma once
// Scene-file mechanics behind load_scene (scene/scene.h): "-D key=value" overrides applied to
// the parsed TOML before validation, and the parts of the file this half owns.
#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/toml_reader.h"
#include "scene/scene.h"

namespace iamatree::scene {

// The top-level keys of a scene file, each read by load_scene alone (docs/SCENES.md); any
// other key is an error with file:line.
struct SceneSection {
    std::string_view key;
    std::string_view what;
};
inline constexpr SceneSection kSceneSections[] = {
    {"title", "free text"},
    {"description", "free text"},
    {"output", "output pattern of render"},
    {"tree", "[[tree]]: a motion and its tree"},
    {"performer", "[[performer]]: a motion drawn as a stick figure"},
    {"camera", "[camera]"},
    {"sun", "[sun]"},
    {"sky", "[sky]"},
    {"ground", "[ground]"},
    {"render", "[render]: settings of the renderer and of the animation's frame rate"},
    {"material", "[[material]]: inline materials"},
    {"calibration_set", "[[calibration_set]]: captures a tree's descriptors are scaled against"},
};

// Applies one "-D key=value": `key` is a dotted path whose parts may carry an index into an
// array of tables ("tree[0].branch[2].length"); missing tables are created, array elements must
// exist. `value` is TOML ("16", "true", "[1, 2, 3]", "\"x\"") or else a bare string.
void apply_define(toml::table& root, const std::string& define);

// Parses the rendering sections of a scene ([camera], [sun], [sky], [ground], [render],
// top-level `output`); `scene_dir` resolves relative paths, `stem` names the default output.
Camera parse_camera(const TomlTable& t);
Sun parse_sun(const TomlTable& t);
Sky parse_sky(const TomlTable& t, const std::string& scene_dir);
Ground parse_ground(const TomlTable& t);
RenderSettings parse_render_settings(const TomlTable& t);

// The scene's content hash (Scene::hash, docs/RENDERING.md "Content hash"): the scene after
// -D overrides in canonical TOML form, without render.frames, render.threads, render.gl_backend and
// output (they change which frames are made, where and how fast, not their pixels), plus the bytes
// of every file it pulls in: motions (trees' and performers'), calibrations, mappings, palettes,
// material files, opacity masks, the environment map, roles and marker-set files and the
// motions of calibration sets. The app folds in the software version
// (render_plan.cpp).
std::string content_hash(const toml::table& table_after_defines, const Scene& scene);
// The part the simulation depends on (Scene::animation_hash, in the cache header): the
// [[tree]] and [[calibration_set]] tables, render.fps and the files they pull in.
std::string animation_hash(const toml::table& table_after_defines, const Scene& scene);

// "//x" -> scene_dir/x (Blender), relative -> current directory, absolute unchanged.
std::string resolve_output_path(const std::string& pattern, const std::string& scene_dir);

}  // namespace iamatree::scene
