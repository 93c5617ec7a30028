#pragma once
// scene::Material (OpenPBR names) -> MaterialParams, and the per-part material table.
#include <string>
#include <vector>

#include "image/image_reader.h"
#include "render/path/bsdf.h"
#include "render/path/frame_scene.h"
#include "scene/scene.h"

namespace iamatree::render {

struct MaterialTable {
    std::vector<MaterialParams> params;
    std::vector<image::FloatImage> masks;
    PartMaterials parts;
};

// Mapping: geometry_thin_walled -> Leaf (diffuse reflection + diffuse transmission with
// transmission_weight), else specular_weight > 0 -> Layered (GGX over diffuse), else Diffuse.
// α = specular_roughness², F0 = ((ior-1)/(ior+1))². base_metalness and subsurface_* are not
// modelled (ignored). Names the scene uses but does not define fall back to built-in defaults
// only for "bark", "leaf" and "ground"; any other missing name is an input error.
MaterialParams material_params(const scene::Material& m);
MaterialTable build_material_table(const scene::Scene& scene);

}  // namespace iamatree::render
