#pragma once
// The CPU half of a raster frame, pure data (no GL): the scene's materials as Blinn-Phong
// parameters, the bark and ground triangle mesh, and one instance record per leaf billboard
// with its corners from scene::leaf_quad, the path tracer's rule, so both renderers put each
// leaf in exactly the same place.
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "image/image_reader.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::render::raster {

// A material as the shaders see it. Mapping from OpenPBR: albedo = base_weight · base_color;
// specular = specular_weight · specular_color, Schlick Fresnel with F0 = ((ior-1)/(ior+1))²,
// Blinn-Phong exponent 2/α² - 2 with α = specular_roughness²; thin-walled materials (leaves)
// are two-sided and pass transmission_weight of the diffuse light through, tinted.
struct ShadingMaterial {
    Vec3f albedo{0.8f};
    float base_weight = 1.0f;
    Vec3f specular{0.0f};
    float f0 = 0.04f;
    float shininess = 1.0f;
    float transmission = 0.0f;
    Vec3f transmission_color{1.0f};
    int mask = -1;  // leaves: index into RasterMaterials::masks; -1 = the analytic outline
};
ShadingMaterial shading_material(const scene::Material& m);

// A leaf mask as a texture: image::opacity_bits (1 inside, 0 outside), the path tracer's own
// threshold. Row 0 = the leaf tip.
struct MaskTexture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> texels;
    image::UvRect bounds;  // of the inside texels: the billboard is cropped to it
};
// The analytic outline's uv bounds: all of v, |2u - 1| <= 0.8584 (the half-width
// 3.4 s(1-s)(1.2-0.4s) peaks at s = 0.4514), with a margin.
inline constexpr image::UvRect kAnalyticLeafBounds{0.07f, 0.93f, 0.0f, 1.0f};
MaskTexture mask_texture(const image::FloatImage& image);

struct RasterMaterials {
    std::vector<ShadingMaterial> table;  // [0] ground
    std::vector<int> bark, leaf;         // per tree, one more for trees the scene does not list
    std::vector<int> performer;          // per [[performer]], one more likewise
    std::vector<MaskTexture> masks;
};
inline constexpr int kMaxMaterials = 16;  // uniform array size in the shaders
// Throws an input error for an unknown material name or more than kMaxMaterials materials.
RasterMaterials raster_materials(const scene::Scene& scene);

struct MeshVertex {
    Vec3f position, normal;
    std::int32_t material;
};
// Trunks and branches (scene::tessellate_trunk / tessellate_branch), the performers' bones and
// joints (scene::tessellate_performer) and, when enabled, the ground square as two triangles.
struct RasterMesh {
    std::vector<MeshVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::size_t bark_vertex_count = 0;  // trees and performers; the ground's come after these
    std::size_t bark_index_count = 0;   // likewise for the indices
};
RasterMesh raster_mesh(const scene::Scene& scene, const scene::FrameGeometry& geometry,
                       const RasterMaterials& materials);

// One billboard: corner0 + u·edge_u + v·edge_v for (u, v) in [0,1]², (0,0) = corner 0 of
// scene::leaf_quad, uv as the path tracer's (v = 1 at the leaf tip).
struct LeafInstance {
    Vec3f corner0, edge_u, edge_v;
    Vec3f albedo;
    std::int32_t material;
};
// Leaves grouped by mask, nearest first within a group (front to back, so llvmpipe's early
// depth test skips the shading of hidden leaves): draw `count` instances from `first`.
struct LeafBatch {
    int mask = -1;
    std::size_t first = 0, count = 0;
};
struct RasterLeaves {
    std::vector<LeafInstance> instances;
    std::vector<std::size_t> source;  // per instance: its index in FrameGeometry::leaves
    std::vector<LeafBatch> batches;
};
RasterLeaves raster_leaves(const scene::Scene& scene, const scene::FrameGeometry& geometry,
                           const RasterMaterials& materials);

// The lights as the shaders see them. Sky: the background per view direction (constant or the
// path tracer's gradient; an environment map is drawn as its mean radiance) and the
// hemispheric ambient term: `up` is the cosine-weighted sky radiance an upward normal receives
// (gradient: horizon + (zenith - horizon)·2/3), `down` what a downward one receives.
struct Lights {
    Vec3f sun_direction{0.0f, 0.0f, 1.0f};  // unit, towards the sun
    Vec3f sun_irradiance{0.0f};             // 0 when the sun is disabled
    bool gradient = false;
    Vec3f zenith{0.0f}, horizon{0.0f}, ground{0.0f}, constant{0.0f};
    Vec3f sky_up{0.0f}, sky_down{0.0f};
};
// Throws an input error for a zero sun direction or a negative / non-finite sky value.
Lights raster_lights(const scene::Scene& scene);
// The background radiance along the unit direction `w`: the constant, or the gradient
// horizon + (zenith - horizon)·w.z above the horizon and `ground` below it.
inline Vec3f sky_radiance(const Lights& l, const Vec3f& w) {
    if (!l.gradient) return l.constant;
    return w.z < 0.0f ? l.ground : l.horizon + (l.zenith - l.horizon) * w.z;
}

// Bounding box of everything that casts a shadow (trunks, branches, leaves), in the frame of
// `to_frame` (world by default); empty if none.
struct Bounds {
    Vec3f lo{1e30f}, hi{-1e30f};
    bool empty() const { return lo.x > hi.x; }
};
Bounds shadow_caster_bounds(const RasterMesh& mesh, const RasterLeaves& leaves,
                            const Mat4f& to_frame = Mat4f(1.0f));

}  // namespace iamatree::render::raster
