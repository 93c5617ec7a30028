#pragma once
// The [[tree]] tables of a scene file, for `simulate`: the other top-level sections a full scene
// may have (camera, sun, sky, ground, render, output, material(s), title, description) are
// accepted without validation here (render validates them); any other key is an error.
#include <string>
#include <vector>

#include "scene/tree_spec.h"

namespace iamatree::pipeline {

// `defines` are "-D key=value" overrides (scene::apply_define), applied before validation.
std::vector<scene::TreeSpec> load_scene_trees(const std::string& path,
                                              const std::vector<std::string>& defines = {});

}  // namespace iamatree::pipeline
