#include "scene/tessellate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace iamatree::scene {
namespace {

// Closed, consistently oriented 2-manifold: every directed edge appears once and its
// reverse once.
void expect_watertight(const Mesh& m) {
    std::map<std::pair<unsigned, unsigned>, int> edges;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    for (const auto& [e, n] : edges) {
        EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used " << n << " times";
        auto it = edges.find({e.second, e.first});
        EXPECT_TRUE(it != edges.end() && it->second == 1)
            << "edge " << e.first << "-" << e.second << " open";
    }
}

// Signed volume by the divergence theorem: V = 1/6 Σ p0 · (p1 × p2).
double volume(const Mesh& m) {
    double v = 0;
    for (const auto& t : m.triangles)
        v += glm::dot(Vec3(m.positions[t[0]]),
                      glm::cross(Vec3(m.positions[t[1]]), Vec3(m.positions[t[2]])));
    return v / 6.0;
}

TEST(Tessellate, TrunkIsWatertightAndOutward) {
    Mesh m;
    TrunkGeometry trunk{{0, 0, 0}, {0, 0, 1}, 0.1f, 0.05f};
    TessellationOptions o;
    o.sides = 64;
    tessellate_trunk(trunk, o, m);
    expect_watertight(m);
    // Frustum volume π h (r0² + r0 r1 + r1²) / 3, polygon slightly smaller.
    const double exact = kPi * 1.0 * (0.01 + 0.005 + 0.0025) / 3.0;
    EXPECT_NEAR(volume(m), exact, 0.01 * exact);
}

TEST(Tessellate, CurvedBranchIsWatertightAndFollowsTheCurve) {
    Mesh m;
    BranchGeometry b{{0, 0, 1}, {0, 0, 1}, {0.5f, 0.2f, 1.3f}, {0, 0, -1}, 0.03f, 0.01f};
    tessellate_branch(b, {}, m);
    expect_watertight(m);
    EXPECT_GT(volume(m), 0.0);
    ASSERT_EQ(m.positions.size(), m.normals.size());
    // The ring centres lie on the curve: the last ring's centroid is p1.
    const int sides = TessellationOptions{}.sides,
              rings = TessellationOptions{}.segments_per_branch + 1;
    Vec3f c(0);
    for (int s = 0; s < sides; ++s) c += m.positions[(rings - 1) * sides + s];
    c /= float(sides);
    EXPECT_NEAR(glm::length(c - b.p1), 0.0f, 1e-5f);
}

// Quad mode (the path tracer's bark): the same tube, its faces as quads, caps flat.
TEST(Tessellate, QuadModeIsTheSameTubeWithFlatCaps) {
    BranchGeometry b{{0, 0, 1}, {0, 0, 1}, {0.5f, 0.2f, 1.3f}, {0, 0, -1}, 0.03f, 0.01f};
    TessellationOptions o;
    Mesh tris, quads;
    tessellate_branch(b, o, tris);
    o.quads = true;
    tessellate_branch(b, o, quads);
    EXPECT_TRUE(quads.triangles.empty());
    const int rings = o.segments_per_branch + 1;
    ASSERT_EQ(quads.quads.size(), static_cast<std::size_t>(o.sides * (rings - 1) + 2 * o.sides));
    // Split as Embree does (v0,v1,v3 and v2,v3,v1; a repeated last index is a triangle): the
    // enclosed volume of the triangle mesh (whose quads are split along the other diagonal).
    Mesh split;
    split.positions = quads.positions;
    for (const auto& q : quads.quads) {
        split.triangles.emplace_back(q.x, q.y, q.w);
        if (q.z != q.w) split.triangles.emplace_back(q.z, q.w, q.y);
    }
    EXPECT_NEAR(volume(split), volume(tris), 2e-3 * std::fabs(volume(tris)));
    // Side quads carry radial normals (orthogonal to the curve), cap quads one flat normal.
    const auto side_quads = static_cast<std::size_t>(o.sides * (rings - 1));
    for (std::size_t i = side_quads; i < quads.quads.size(); ++i) {
        const auto& q = quads.quads[i];
        const Vec3f n = quads.normals[q.x];
        for (unsigned k : {q.y, q.z, q.w}) EXPECT_NEAR(glm::dot(quads.normals[k], n), 1.0f, 1e-5f);
    }
    const auto& q0 = quads.quads[0];
    EXPECT_LT(glm::dot(quads.normals[q0.x], quads.normals[q0.y]), 0.99f);  // smooth, not flat
}

TEST(Tessellate, LeafQuadFacesTheCameraAndKeepsItsSize) {
    Camera cam;
    cam.position = {0, -5, 1};
    cam.look_at = {0, 0, 1};
    LeafGeometry leaf;
    leaf.position = {0, 0, 1};
    leaf.size = 0.1f;
    leaf.velocity = {0, 0, 0};
    LeafQuad q = leaf_quad(leaf, cam);
    const Vec3f n =
        glm::normalize(glm::cross(q.corners[1] - q.corners[0], q.corners[3] - q.corners[0]));
    EXPECT_NEAR(std::abs(n.y), 1.0f, 1e-5f);  // normal along the view axis
    EXPECT_LT(n.y, 0.0f);                     // counter-clockwise seen from the camera
    EXPECT_NEAR(glm::length(q.corners[1] - q.corners[0]), 0.1f, 1e-6f);
    // Rotation by dot(up, velocity): velocity (0,0,π/2) turns the quad by 90°.
    leaf.velocity = {0, 0, float(kPi / 2)};
    LeafQuad r = leaf_quad(leaf, cam);
    EXPECT_NEAR(glm::dot(glm::normalize(r.corners[1] - r.corners[0]), Vec3f(0, 0, 1)), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace iamatree::scene
