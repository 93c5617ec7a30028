// The CPU half of a raster frame: leaf billboards by the path tracer's rule, materials, mesh.
#include "render/raster/raster_scene.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/render_fixtures.h"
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
    for (std::size_t i = 0; i < g.leaves.size(); ++i) {
        const scene::LeafQuad q = scene::leaf_quad(g.leaves[i], s.camera);
        const LeafInstance& l = leaves.instances[i];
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
}

}  // namespace
}  // namespace iamatree::render::raster
