// The bark as a quad mesh: the tessellation's error bound, smooth normals, motion-blur steps.
#include "render/path/bark_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/path/device.h"
#include "render/path/frame_scene.h"
#include "render_fixtures.h"

namespace iamatree::render {
namespace {

TEST(BarkMesh, SidesMeetTheSilhouetteBoundAndShrinkWithTheRadius) {
    const float tree = 0.1f;
    int previous = kMaxSides + 1;
    for (float r : {0.1f, 0.05f, 0.02f, 0.01f, 0.004f, 0.001f}) {
        const int n = tube_sides(r, tree);
        EXPECT_LE(n, previous) << r;
        previous = n;
        if (n > kMinSides && n < kMaxSides) {
            // The least n: the sagitta r (1 - cos(π/n)) is within the bound, with n - 1 it is not.
            EXPECT_LE(r * (1.0f - std::cos(float(kPi) / n)), kSilhouetteError * tree * 1.0001f);
            EXPECT_GT(r * (1.0f - std::cos(float(kPi) / (n - 1))), kSilhouetteError * tree);
        }
    }
    EXPECT_EQ(tube_sides(0.0f, tree), kMinSides);
    EXPECT_EQ(tube_sides(1e-6f, tree), kMinSides);
}

// Rays towards a straight trunk's axis from all around: the hit lies on the true cylinder
// within the bound and the shading normal is the true radial direction within a facet's angle.
TEST(BarkMesh, TrunkHitsLieOnTheCylinderWithItsNormal) {
    Device device;
    FrameScene fs(device, {});
    scene::FrameGeometry g;
    g.trees.resize(1);
    g.trees[0].trunk = {{0, 0, 0}, {0, 0, 2}, 0.1f, 0.1f};
    PartMaterials pm;
    pm.bark = {0};
    fs.update(g, test::base_scene().camera, pm, 0.0f, 0.0f);
    const int sides = tube_sides(0.1f, 0.1f);
    for (int k = 0; k < 97; ++k) {
        const float phi = 2.0f * float(kPi) * float(k) / 97.0f;
        const Vec3f radial(std::cos(phi), std::sin(phi), 0.0f);
        Hit h;
        ASSERT_TRUE(fs.intersect(radial * 3.0f + Vec3f(0, 0, 1), -radial, 1e30f, h)) << k;
        EXPECT_EQ(h.part, HitPart::Bark);
        const float r = 3.0f - h.t;  // distance of the hit from the axis
        EXPECT_LE(r, 0.1f + 1e-5f);
        EXPECT_GE(r, 0.1f - kSilhouetteError * 0.1f - 1e-5f);
        EXPECT_NEAR(glm::length(h.ns), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(h.ns, radial), std::cos(float(kPi) / sides) - 1e-5f);
        EXPECT_GT(glm::dot(h.ns, h.ng), 0.0f);  // on the geometric normal's side
    }
}

// Motion blur: every instant has the same topology; the normal at an instant blends the steps.
TEST(BarkMesh, TimeStepsShareTheTopologyAndBlendTheNormals) {
    scene::FrameGeometry g = test::small_tree(0);
    g.shutter_open_s = 0.0;
    g.shutter_close_s = 0.02;
    g.tree_steps = {g.trees, g.trees};
    for (auto& b : g.tree_steps[1][0].branches) b.p1.x += 0.2f;  // the tips swing
    const BarkMesh m = build_bark_mesh(g, {3});
    ASSERT_EQ(m.steps(), 2u);
    EXPECT_EQ(m.positions[0].size(), m.positions[1].size());
    EXPECT_EQ(m.material.size(), m.quads.size());
    for (int mat : m.material) EXPECT_EQ(mat, 3);
    for (unsigned prim = 0; prim < m.quads.size(); prim += 7) {
        const Vec3f a = bark_normal(m, prim, 0.3f, 0.6f, 0.0f);
        const Vec3f b = bark_normal(m, prim, 0.3f, 0.6f, 1.0f);
        const Vec3f mid = bark_normal(m, prim, 0.3f, 0.6f, 0.5f);
        EXPECT_NEAR(glm::length(mid - 0.5f * (a + b)), 0.0f, 1e-5f);
    }
    // A still frame of the same trees: the mesh of the first instant.
    scene::FrameGeometry still = test::small_tree(0);
    const BarkMesh s = build_bark_mesh(still, {3});
    EXPECT_EQ(s.steps(), 1u);
    EXPECT_EQ(s.quads, m.quads);
}

}  // namespace
}  // namespace iamatree::render
