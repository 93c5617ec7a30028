#include "scene/part_materials.h"

#include "core/error.h"

namespace iamatree::scene {
namespace {
Material builtin(const std::string& name) {
    Material m;
    m.name = name;
    m.file = "<built-in>";
    if (name == "bark") {
        m.base_color = {0.16, 0.11, 0.07};
        m.specular_weight = 0.5;
        m.specular_roughness = 0.6;
    } else if (name == "leaf") {
        m.base_color = {0.2, 0.4, 0.08};
        m.transmission_weight = 0.35;
        m.geometry_thin_walled = true;
    } else if (name == "performer") {  // as materials/performer.toml
        m.base_color = {0.45, 0.5, 0.6};
        m.specular_weight = 0.5;
        m.specular_roughness = 0.4;
    } else {  // ground
        m.base_color = {0.25, 0.23, 0.2};
    }
    return m;
}
}  // namespace

Material resolve_material(const Scene& scene, const std::string& name) {
    for (const auto& m : scene.materials)
        if (m.name == name) return m;
    if (name != "bark" && name != "leaf" && name != "ground" && name != "performer")
        throw_input_error(
            SourceLoc{scene.file},
            "material '" + name + "' is used but not defined (expected a materials/*.toml entry)");
    return builtin(name);
}

}  // namespace iamatree::scene
