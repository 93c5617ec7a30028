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
// transmission_weight, and subsurface_weight as extra diffuse transmission in subsurface_color),
// else specular_weight > 0 or base_metalness > 0 -> Layered, else Diffuse; every kind honours
// base_metalness (GGX conductor), specular_* (GGX dielectric layer; not on Diffuse, where it is
// 0), base_diffuse_roughness (EON) and subsurface_weight (bsdf.h has the formulas).
// α = specular_roughness², F0 = ((ior-1)/(ior+1))². Not modelled here (the material parser
// warns with file:line): subsurface_radius, transmission on solids, geometry_opacity.
// Names the scene uses but does not define fall back to built-in defaults only for "bark",
// "leaf" and "ground"; any other missing name is an input error.
MaterialParams material_params(const scene::Material& m);
MaterialTable build_material_table(const scene::Scene& scene);

}  // namespace iamatree::render
