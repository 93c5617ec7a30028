#include "render/path/materials.h"

#include <cmath>

#include "core/error.h"
#include "scene/part_materials.h"

namespace iamatree::render {

MaterialParams material_params(const scene::Material& m) {
    MaterialParams p;
    const bool layered = m.specular_weight > 0.0 || m.base_metalness > 0.0;
    p.kind =
        m.geometry_thin_walled ? BsdfKind::Leaf : (layered ? BsdfKind::Layered : BsdfKind::Diffuse);
    p.base_color = Vec3f(m.base_color);
    p.base_weight = static_cast<float>(m.base_weight);
    p.metalness = static_cast<float>(m.base_metalness);
    if (p.metalness > 0.0f) warm_up_bsdf_tables();
    p.diffuse_roughness = static_cast<float>(m.base_diffuse_roughness);
    p.specular_weight = static_cast<float>(m.specular_weight);
    p.specular_color = Vec3f(m.specular_color);
    p.alpha = static_cast<float>(m.specular_roughness * m.specular_roughness);
    const double r = (m.specular_ior - 1.0) / (m.specular_ior + 1.0);
    p.f0 = static_cast<float>(r * r);
    p.transmission = static_cast<float>(m.transmission_weight);
    p.transmission_color = Vec3f(m.transmission_color);
    p.subsurface = static_cast<float>(m.subsurface_weight);
    p.subsurface_color = Vec3f(m.subsurface_color);
    p.opacity = static_cast<float>(m.geometry_opacity);
    return p;
}

MaterialTable build_material_table(const scene::Scene& scene) {
    MaterialTable table;
    std::vector<std::string> names;
    auto resolve = [&](const std::string& name, bool want_mask) -> int {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == name) return static_cast<int>(i);
        const scene::Material material = scene::resolve_material(scene, name);
        const scene::Material* found = &material;
        MaterialParams p = material_params(*found);
        if (want_mask && !found->opacity_mask.empty()) {
            table.masks.push_back(image::read_float_image(found->opacity_mask));
            p.mask = static_cast<int>(table.masks.size()) - 1;
        }
        names.push_back(name);
        table.params.push_back(p);
        return static_cast<int>(table.params.size()) - 1;
    };
    table.parts.ground = resolve(scene.ground.material, false);
    for (const auto& tree : scene.trees) {
        table.parts.bark.push_back(resolve(tree.bark_material, false));
        const int leaf = resolve(tree.leaf_material, true);
        table.parts.leaf.push_back(leaf);
        table.parts.leaf_mask.push_back(table.params[static_cast<std::size_t>(leaf)].mask);
        table.parts.leaf_opacity.push_back(table.params[static_cast<std::size_t>(leaf)].opacity);
    }
    for (const auto& performer : scene.performers)
        table.parts.performer.push_back(resolve(performer.material, false));
    table.parts.performer.push_back(resolve("performer", false));
    // Frames with more trees than the scene lists (hand-built test geometry) use the defaults.
    table.parts.bark.push_back(resolve("bark", false));
    table.parts.leaf.push_back(resolve("leaf", true));
    table.parts.leaf_mask.push_back(
        table.params[static_cast<std::size_t>(table.parts.leaf.back())].mask);
    table.parts.leaf_opacity.push_back(
        table.params[static_cast<std::size_t>(table.parts.leaf.back())].opacity);
    return table;
}

}  // namespace iamatree::render
