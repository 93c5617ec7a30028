// The CPU half of a raster frame: leaf billboards by the path tracer's rule, materials, mesh.
#include "render/raster/raster_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "render/render_fixtures.h"
#include "scene/camera_projection.h"
#include "scene/tessellate.h"

namespace iamatree::render::raster {
namespace {

TEST(RasterScene, LeafInstancesAreThePathTracersBillboards) {
    scene::Scene s = test::base_scene();
    const scene::FrameGeometry g = test::small_tree(40);
    const RasterMaterials m = raster_materials(s);
    const RasterLeaves leaves = raster_leaves(s, g, m);
    ASSERT_EQ(leaves.instances.size(), g.leaves.size());
    ASSERT_EQ(leaves.batches.size(), 1u);  // one mask (the analytic outline) -> one draw
    EXPECT_EQ(leaves.batches[0].mask, -1);
    ASSERT_EQ(leaves.source.size(), g.leaves.size());
    const scene::CameraFrame cam = scene::camera_frame(s.camera);
    float previous_depth = -1e30f;
    std::vector<bool> seen(g.leaves.size(), false);
    for (std::size_t k = 0; k < leaves.instances.size(); ++k) {
        const std::size_t i = leaves.source[k];  // instances are sorted nearest first
        ASSERT_LT(i, g.leaves.size());
        EXPECT_FALSE(seen[i]);
        seen[i] = true;
        const scene::LeafQuad q = scene::leaf_quad(g.leaves[i], s.camera);
        const LeafInstance& l = leaves.instances[k];
        const float depth = glm::dot(0.5f * (q.corners[0] + q.corners[2]) - Vec3f(cam.position),
                                     Vec3f(cam.forward));
        EXPECT_GE(depth, previous_depth);
        previous_depth = depth;
        EXPECT_EQ(l.corner0, q.corners[0]);  // the shader adds the edges: float rounding only
        EXPECT_LT(glm::length(l.corner0 + l.edge_u - q.corners[1]), 1e-6f);
        EXPECT_LT(glm::length(l.corner0 + l.edge_v - q.corners[3]), 1e-6f);
        EXPECT_LT(glm::length(l.corner0 + l.edge_u + l.edge_v - q.corners[2]), 1e-6f);
        EXPECT_EQ(l.albedo, g.leaves[i].albedo);  // base_weight 1
    }
}

TEST(RasterScene, MaterialsMapFromOpenPbr) {
    scene::Material bark = test::material("bark", {0.2, 0.1, 0.05});
    bark.base_weight = 0.5;
    bark.specular_weight = 0.5;
    bark.specular_roughness = 0.5;  // α = 0.25 -> exponent 2/α² - 2 = 30
    bark.specular_ior = 1.5;        // F0 = 0.04
    const ShadingMaterial m = shading_material(bark);
    EXPECT_FLOAT_EQ(m.albedo.x, 0.1f);
    EXPECT_FLOAT_EQ(m.shininess, 30.0f);
    EXPECT_NEAR(m.f0, 0.04f, 1e-6f);
    EXPECT_FLOAT_EQ(m.specular.x, 0.5f);
    EXPECT_EQ(m.transmission, 0.0f);  // solids transmit nothing

    scene::Scene s = test::base_scene();
    s.materials.push_back(test::material("unknown-name-in-tree", {1, 1, 1}));
    scene::TreeSpec tree;
    tree.bark_material = "no-such-material";
    s.trees.push_back(tree);
    EXPECT_THROW(raster_materials(s), iamatree::Error);
}

TEST(RasterScene, MeshHoldsEveryTubeAndTheGroundLast) {
    scene::Scene s = test::base_scene();
    s.ground.enabled = true;
    const scene::FrameGeometry g = test::small_tree(0);
    const RasterMaterials m = raster_materials(s);
    const RasterMesh mesh = raster_mesh(s, g, m);
    scene::Mesh expected;
    scene::tessellate_trunk(g.trees[0].trunk, {}, expected);
    for (const auto& b : g.trees[0].branches) scene::tessellate_branch(b, {}, expected);
    EXPECT_EQ(mesh.bark_vertex_count, expected.positions.size());
    EXPECT_EQ(mesh.vertices.size(), expected.positions.size() + 4);
    EXPECT_EQ(mesh.indices.size(), 3 * (expected.triangles.size() + 2));
    EXPECT_EQ(mesh.vertices.back().material, 0);  // the ground's material is [0]
    const Bounds b = shadow_caster_bounds(mesh, {});
    EXPECT_NEAR(b.lo.z, 0.0f, 0.1f);  // the ground (z = 0, 100 m wide) is not a caster
    EXPECT_LT(b.hi.x - b.lo.x, 3.0f);
    // The same bounds in another frame (the shadow map fits them as the sun sees them).
    const Mat4f shift = glm::translate(Mat4f(1.0f), Vec3f(1.0f, -2.0f, 3.0f));
    const Bounds moved = shadow_caster_bounds(mesh, {}, shift);
    EXPECT_NEAR(moved.lo.x, b.lo.x + 1.0f, 1e-5f);
    EXPECT_NEAR(moved.hi.z, b.hi.z + 3.0f, 1e-5f);
}

TEST(RasterScene, MaskBoundsCropTheBillboardToTheInsideTexels) {
    // 4 × 2 texels, row 0 = the tip (v = 1): inside are (1,0) and (2,1).
    const std::vector<std::uint8_t> bits = {0, 1, 0, 0, 0, 0, 1, 0};
    const image::UvRect r = image::opacity_uv_bounds(bits, 4, 2);
    EXPECT_FLOAT_EQ(r.u0, 0.25f);
    EXPECT_FLOAT_EQ(r.u1, 0.75f);
    EXPECT_FLOAT_EQ(r.v0, 0.0f);
    EXPECT_FLOAT_EQ(r.v1, 1.0f);
    const image::UvRect tip = image::opacity_uv_bounds({0, 1, 0, 0, 0, 0, 0, 0}, 4, 2);
    EXPECT_FLOAT_EQ(tip.v0, 0.5f);  // only the top row
    EXPECT_FLOAT_EQ(tip.u1, 0.5f);
    const image::UvRect none = image::opacity_uv_bounds(std::vector<std::uint8_t>(8, 0), 4, 2);
    EXPECT_EQ(none.u1 - none.u0, 1.0f);  // nothing inside: the whole square
    // The analytic outline fits its bounds: the half-width at its widest is inside them.
    for (int i = 0; i <= 1000; ++i) {
        const float sv = static_cast<float>(i) / 1000.0f;
        const float half = 3.4f * sv * (1.0f - sv) * (1.2f - 0.4f * sv);
        EXPECT_LE(0.5f * (1.0f + half), kAnalyticLeafBounds.u1);
        EXPECT_GE(0.5f * (1.0f - half), kAnalyticLeafBounds.u0);
    }
}

TEST(RasterScene, SkyBehindTheSurfacesIsThePathTracersGradient) {
    Lights l;
    l.gradient = true;
    l.zenith = Vec3f(0.2f, 0.4f, 0.8f);
    l.horizon = Vec3f(0.8f);
    l.ground = Vec3f(0.3f, 0.2f, 0.1f);
    EXPECT_LT(glm::length(sky_radiance(l, Vec3f(0.0f, 0.0f, 1.0f)) - l.zenith), 1e-6f);
    EXPECT_EQ(sky_radiance(l, Vec3f(1.0f, 0.0f, 0.0f)), l.horizon);
    EXPECT_EQ(sky_radiance(l, glm::normalize(Vec3f(1.0f, 0.0f, -0.1f))), l.ground);
    const Vec3f half = sky_radiance(l, Vec3f(0.0f, std::sqrt(0.75f), 0.5f));
    EXPECT_NEAR(half.z, 0.8f, 1e-6f);  // horizon + (zenith - horizon)·½ in blue: 0.8 + 0·½
    EXPECT_NEAR(half.x, 0.5f, 1e-6f);
    l.gradient = false;
    l.constant = Vec3f(0.5f);
    EXPECT_EQ(sky_radiance(l, Vec3f(0.0f, 0.0f, -1.0f)), l.constant);
}

}  // namespace
}  // namespace iamatree::render::raster
