#pragma once
// Which material draws each part of a frame (ground, each tree's bark and leaves), resolved the
// same way for every renderer: by name in Scene::materials, falling back to built-in defaults
// for "bark", "leaf", "ground" and "performer" only (scenes built in code, tests); any other
// missing name is an input error.
#include <string>

#include "scene/scene.h"

namespace iamatree::scene {

// The scene's material `name`, or the built-in default of that name.
Material resolve_material(const Scene& scene, const std::string& name);

}  // namespace iamatree::scene
