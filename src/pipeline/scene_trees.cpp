#include "pipeline/scene_trees.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "scene/scene_file.h"

namespace iamatree::pipeline {

std::vector<scene::TreeSpec> load_scene_trees(const std::string& path,
                                              const std::vector<std::string>& defines) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw_input_error(path, 0, "scene file not found");
    TomlDocument doc = parse_toml_string(read_file(path, 64u << 20), path);
    for (const std::string& d : defines) scene::apply_define(doc.table, d);
    const TomlTable root = doc.root();
    const std::string dir =
        std::filesystem::absolute(path).lexically_normal().parent_path().string();
    for (const char* key : {"camera", "sun", "sky", "ground", "render", "output", "materials",
                            "material", "title", "description"})
        root.accept(key);
    std::vector<scene::TreeSpec> trees;
    for (const TomlTable& t : root.table_array("tree"))
        trees.push_back(scene::parse_tree_spec(t, dir));
    root.reject_unknown();
    if (trees.empty())
        throw_input_error(path, 0, "no [[tree]] table (a scene needs at least one tree)");
    return trees;
}

}  // namespace iamatree::pipeline
