// Leaf billboards: alpha-cut outline, orientation rule, static BVH reuse.
#include "render/path/frame_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "render/path/camera.h"
#include "render/path/device.h"
#include "render_fixtures.h"
#include "scene/tessellate.h"

namespace iamatree::render {
namespace {

TEST(FrameScene, RaysThroughTheCutPartOfALeafHitWhatIsBehind) {
    Device device;
    FrameScene fs(device, {});
    scene::Scene s = test::base_scene();
    const Camera cam(s.camera, 40, 30);
    scene::FrameGeometry g;
    scene::LeafGeometry leaf;
    leaf.position = {0.0f, 0.0f, 1.0f};
    leaf.velocity = {0.3f, 0.0f, 0.5f};  // rotated by dot(up, v) = 0.5 rad
    leaf.size = 0.4f;
    g.leaves.push_back(leaf);
    PartMaterials pm;
    pm.leaf = {0};
    pm.leaf_mask = {-1};
    fs.update(g, s.camera, pm, -1.0f, 0.0f);  // no ground: what is behind is nothing

    // Quad corners 0..3 = (-x,-y), (+x,-y), (+x,+y), (-x,+y); y runs stem -> tip.
    const scene::LeafQuad q = scene::leaf_quad(leaf, s.camera);
    const Vec3f ax = 0.5f * (q.corners[1] - q.corners[0]),
                ay = 0.5f * (q.corners[3] - q.corners[0]);
    Rng rng = Rng::for_key(1, RngPurpose::Test);
    int agree = 0, inside = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        const float x = rng.uniform_float() * 2.0f - 1.0f, y = rng.uniform_float() * 2.0f - 1.0f;
        const Vec3f target = leaf.position + x * ax + y * ay;
        const Vec3f dir = glm::normalize(target - cam.position());
        Hit h;
        const bool hit = fs.intersect(cam.position(), dir, 1e30f, h);
        const bool expect = analytic_leaf_inside(x, y);
        inside += expect;
        agree += hit == expect;
        // Shadow rays see the same outline.
        EXPECT_EQ(fs.occluded(cam.position(), dir, 1e30f), hit);
    }
    EXPECT_GT(inside, n / 3);
    EXPECT_LT(inside, n);
    EXPECT_GE(agree, n - n / 200);  // only rays within float error of the outline may differ
}

// One leaf of edge 0.4 at (0, 0, 1) facing the base scene's camera, in its own FrameScene.
struct OneLeafScene {
    Device device;
    FrameScene fs;
    scene::Scene s = test::base_scene();
    Camera cam{s.camera, 40, 30};
    scene::LeafGeometry leaf;
    OneLeafScene(const std::vector<image::FloatImage>& masks, PartMaterials pm)
        : fs(device, masks) {
        leaf.position = {0.0f, 0.0f, 1.0f};
        leaf.size = 0.4f;
        scene::FrameGeometry g;
        g.leaves.push_back(leaf);
        pm.leaf = {0};
        fs.update(g, s.camera, pm, -1.0f, 0.0f);  // no ground: what is behind is nothing
    }
};

TEST(FrameScene, MaskedLeafIsCutExactlyToItsMaskWhateverTheCrop) {
    // A 16×16 mask whose inside is columns 4..7, rows 2..9 (row 0 = tip): the Embree quad is
    // cropped to that box, and rays must still hit exactly the inside texels.
    image::FloatImage mask;
    mask.width = mask.height = 16;
    mask.channels = 1;
    mask.pixels.assign(256, 0.0f);
    for (int y = 2; y <= 9; ++y)
        for (int x = 4; x <= 7; ++x) mask.pixels[static_cast<std::size_t>(y * 16 + x)] = 1.0f;
    mask.pixels[static_cast<std::size_t>(5 * 16 + 5)] = 0.0f;  // a hole inside the box
    PartMaterials pm;
    pm.leaf_mask = {0};
    const OneLeafScene one({mask}, pm);
    const FrameScene& fs = one.fs;
    const Camera& cam = one.cam;
    const scene::LeafQuad q = scene::leaf_quad(one.leaf, one.s.camera);
    const Vec3f eu = q.corners[1] - q.corners[0], ev = q.corners[3] - q.corners[0];
    int hits = 0, wrong = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {  // one ray through each texel centre
            const float u = (static_cast<float>(x) + 0.5f) / 16.0f,
                        v = 1.0f - (static_cast<float>(y) + 0.5f) / 16.0f;
            const Vec3f dir = glm::normalize(q.corners[0] + eu * u + ev * v - cam.position());
            Hit h;
            const bool hit = fs.intersect(cam.position(), dir, 1e30f, h);
            const bool inside = mask.pixels[static_cast<std::size_t>(y * 16 + x)] >= 0.5f;
            hits += hit;
            wrong += hit != inside;
            EXPECT_EQ(fs.occluded(cam.position(), dir, 1e30f), hit) << x << "," << y;
        }
    EXPECT_EQ(hits, 31);
    EXPECT_EQ(wrong, 0);
}

TEST(FrameScene, LeafOpacityKeepsThatFractionOfHitsDeterministically) {
    PartMaterials pm;
    pm.leaf_mask = {-1};
    pm.leaf_opacity = {0.3f};
    const OneLeafScene one({}, pm);
    const FrameScene& fs = one.fs;
    const Camera& cam = one.cam;
    const scene::LeafGeometry& leaf = one.leaf;
    const scene::LeafQuad q = scene::leaf_quad(leaf, one.s.camera);
    const Vec3f ax = 0.5f * (q.corners[1] - q.corners[0]),
                ay = 0.5f * (q.corners[3] - q.corners[0]);
    Rng rng = Rng::for_key(2, RngPurpose::Test);
    int inside = 0, hits = 0;
    for (int i = 0; i < 20000; ++i) {
        const float x = rng.uniform_float() * 2.0f - 1.0f, y = rng.uniform_float() * 2.0f - 1.0f;
        if (!analytic_leaf_inside(x, y)) continue;
        const Vec3f dir = glm::normalize(leaf.position + x * ax + y * ay - cam.position());
        Hit h;
        const bool hit = fs.intersect(cam.position(), dir, 1e30f, h);
        ++inside;
        hits += hit;
        EXPECT_EQ(fs.occluded(cam.position(), dir, 1e30f), hit);  // the same ray, the same answer
        Hit again;
        EXPECT_EQ(fs.intersect(cam.position(), dir, 1e30f, again), hit);
    }
    EXPECT_GT(inside, 5000);
    EXPECT_NEAR(static_cast<double>(hits) / inside, 0.3, 0.02);
}

TEST(FrameScene, PacketQueriesFindTheSameHitsAsSingleRays) {
    Device device;
    FrameScene fs(device, {});
    const scene::FrameGeometry g = test::small_tree(400);
    PartMaterials pm;
    pm.bark = {1};
    pm.leaf = {2};
    pm.leaf_mask = {-1};
    pm.ground = 3;
    const scene::Scene s = test::base_scene();
    fs.update(g, s.camera, pm, 0.0f, 5.0f);
    const Camera cam(s.camera, 40, 30);
    Rng rng = Rng::for_key(3, RngPurpose::Test);
    int parts[4] = {0, 0, 0, 0};
    for (int p = 0; p < 400; ++p) {
        const int count = 1 + p % FrameScene::kPacket;  // partial packets too
        Vec3f org[FrameScene::kPacket], dir[FrameScene::kPacket];
        for (int i = 0; i < count; ++i) {
            const CameraRay r = cam.generate(
                {rng.uniform_float() * 40.0f, rng.uniform_float() * 30.0f}, {0.5f, 0.5f});
            org[i] = r.origin;
            dir[i] = r.direction;
        }
        Hit hits[FrameScene::kPacket];
        bool found[FrameScene::kPacket];
        fs.intersect_packet(org, dir, count, hits, found);
        for (int i = 0; i < count; ++i) {
            Hit h;
            const bool f = fs.intersect(org[i], dir[i], 1e30f, h);
            ASSERT_EQ(found[i], f) << p << "/" << i;
            if (!f) continue;
            EXPECT_EQ(hits[i].part, h.part);
            EXPECT_EQ(hits[i].material, h.material);
            EXPECT_NEAR(hits[i].t, h.t, 1e-4f * h.t);
            ++parts[static_cast<int>(h.part)];
        }
    }
    EXPECT_GT(parts[static_cast<int>(HitPart::Ground)], 20);
    EXPECT_GT(parts[static_cast<int>(HitPart::Leaf)], 20);
    EXPECT_GT(parts[static_cast<int>(HitPart::Bark)], 5);
}

TEST(FrameScene, StaticBvhRebuiltOnlyWhenTheTreeChanges) {
    Device device;
    FrameScene fs(device, {});
    scene::FrameGeometry g = test::small_tree(100);
    PartMaterials pm;
    pm.bark = {0};
    pm.leaf = {0};
    pm.leaf_mask = {-1};
    EXPECT_TRUE(fs.update(g, test::base_scene().camera, pm, 0.0f, 10.0f).static_rebuilt);
    g.leaves[0].position.x += 0.1f;
    EXPECT_FALSE(fs.update(g, test::base_scene().camera, pm, 0.0f, 10.0f).static_rebuilt);
    g.trees[0].branches[1].p1.z += 0.01f;
    EXPECT_TRUE(fs.update(g, test::base_scene().camera, pm, 0.0f, 10.0f).static_rebuilt);
}

TEST(FrameScene, BranchCurvesFollowTheHermiteSpline) {
    Device device;
    FrameScene fs(device, {});
    scene::FrameGeometry g = test::small_tree(0);
    PartMaterials pm;
    pm.bark = {0};
    fs.update(g, test::base_scene().camera, pm, 0.0f, 0.0f);
    const auto& b = g.trees[0].branches[0];
    // A ray straight down onto the spline's mid point hits the branch top within its radius.
    const Vec3f mid = 0.5f * (b.p0 + b.p1) + 0.125f * (b.m0 - b.m1);  // p(0.5)
    Hit h;
    ASSERT_TRUE(fs.intersect(mid + Vec3f(0, 0, 5), Vec3f(0, 0, -1), 1e30f, h));
    const float z = 5.0f - h.t + mid.z;
    EXPECT_GT(z, mid.z);
    EXPECT_LT(z, mid.z + 0.04f);
    EXPECT_EQ(h.part, HitPart::Bark);
}

TEST(Device, ConfigPinsTheIsa) {
    Device d;
    EXPECT_NE(d.config().find("max_isa=avx2"), std::string::npos);
    Device e("threads=1");
    EXPECT_EQ(e.config().rfind("max_isa=avx2", 0), 0u);
}

}  // namespace
}  // namespace iamatree::render
