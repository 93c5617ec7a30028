// camera.frame: what is framed lands inside the film with the margin, touching it (through the
// shared projection, scene::world_to_ndc), for any view; SceneCamera per frame.
#include "pipeline/camera_framing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "pipeline/scene_camera.h"
#include "scene/camera_projection.h"

namespace iamatree::pipeline {
namespace {

struct Extent {
    double max_x = 0.0, max_y = 0.0;  // largest |NDC x| and |NDC y| of the points
};

// Every point through the shared projection; fails if one falls outside the kept NDC square.
Extent project(const scene::Camera& c, int w, int h, const std::vector<Vec3>& points,
               double margin) {
    const glm::dmat4 m(scene::world_to_ndc(c, w, h));
    Extent e;
    for (const Vec3& p : points) {
        const glm::dvec4 q = m * glm::dvec4(p, 1.0);
        EXPECT_GT(q.w, 0.0) << "behind the camera";
        const double x = q.x / q.w, y = q.y / q.w;
        EXPECT_LE(std::abs(x), 1.0 - 2.0 * margin + 1e-4);
        EXPECT_LE(std::abs(y), 1.0 - 2.0 * margin + 1e-4);
        e.max_x = std::max(e.max_x, std::abs(x));
        e.max_y = std::max(e.max_y, std::abs(y));
    }
    return e;
}

std::vector<Vec3> random_points(std::uint64_t seed, Vec3 lo, Vec3 hi, int n) {
    std::vector<Vec3> out;
    Rng rng(seed);
    for (int i = 0; i < n; ++i) {
        const double x = rng.uniform_double(), y = rng.uniform_double(), z = rng.uniform_double();
        out.push_back(lo + (hi - lo) * Vec3(x, y, z));
    }
    return out;
}

// Points as spheres of radius 0 (the fit pads them to 1 cm; the tolerance below covers it).
void expect_tight(const scene::Camera& view, int w, int h, double margin,
                  const std::vector<Vec3>& points) {
    FramingFit fit(view, w, h, margin);
    for (const Vec3& p : points) fit.add({p, 0.0});
    const scene::Camera c = fit.camera();
    // The view direction, up and fov are kept.
    EXPECT_NEAR(glm::length(glm::normalize(c.look_at - c.position) -
                            glm::normalize(view.look_at - view.position)),
                0.0, 1e-9);
    EXPECT_EQ(c.fov_deg, view.fov_deg);
    const Extent e = project(c, w, h, points, margin);
    // At least one point near the edge of the tighter direction.
    EXPECT_GT(std::max(e.max_x, e.max_y), 1.0 - 2.0 * margin - 0.02) << e.max_x << " " << e.max_y;
}

TEST(CameraFraming, FillsTheFilmWithTheMarginForAnyView) {
    scene::Camera front;
    front.position = {0, -6, 1.2};
    front.look_at = {0, 0, 1};
    front.fov_deg = 34;
    // A wide row (binds horizontally at 16:9) and a tall column (binds vertically).
    expect_tight(front, 1280, 720, 0.05, random_points(1, {-3, -0.5, 0}, {3, 0.5, 2}, 400));
    expect_tight(front, 1280, 720, 0.05, random_points(2, {-0.3, -0.3, 0}, {0.3, 0.3, 3}, 400));
    scene::Camera above = front;
    above.position = {4, 5, 6};
    above.look_at = {0, 0, 0};
    above.fov_deg = 60;
    expect_tight(above, 640, 640, 0.0, random_points(3, {-1, -2, 0}, {1, 2, 1}, 400));
    expect_tight(above, 300, 900, 0.2, random_points(4, {-1, -2, 0}, {1, 2, 1}, 400));
}

TEST(CameraFraming, DefaultViewLooksFromTheFrontRightAndDown) {
    scene::CameraFraming f;
    f.target = scene::FrameTarget::Trees;
    const scene::Camera view = framing_view(scene::Camera{}, f);
    const Vec3 fwd = glm::normalize(view.look_at - view.position);
    EXPECT_GT(fwd.y, 0.0);  // looks towards +Y, from -Y
    EXPECT_LT(fwd.x, 0.0);  // from +X
    EXPECT_NEAR(std::asin(-fwd.z) * 180.0 / kPi, scene::kDefaultFramingElevationDeg, 1e-9);
    f.has_direction = true;
    EXPECT_EQ(framing_view(scene::Camera{}, f).look_at, scene::Camera{}.look_at);
}

// A frame with two trees (one with a leaf far to the right) and a performer.
scene::FrameGeometry two_trees_and_a_performer() {
    scene::FrameGeometry g;
    for (float x : {-1.0f, 1.0f}) {
        scene::TreeGeometry t;
        t.trunk.p0 = {x, 0, 0};
        t.trunk.p1 = {x, 0, 1};
        scene::BranchGeometry b;
        b.p0 = t.trunk.p1;
        b.m0 = {0, 0, 1};
        b.p1 = {x + 0.3f, 0, 1.8f};
        b.m1 = {0, 0, -0.5f};
        t.branches.push_back(b);
        g.trees.push_back(t);
    }
    scene::LeafGeometry leaf;
    leaf.tree = 1;
    leaf.position = {3.0f, 0.0f, 1.0f};
    g.leaves.push_back(leaf);
    scene::PerformerGeometry p;
    p.bones.push_back({{0, -2, 0}, {0, -2, 1.7f}, 0.02f});
    p.joints.push_back({{0, -2, 1.7f}, 0.1f});
    g.performers.push_back(p);
    return g;
}

TEST(CameraFraming, FramesOnlyTheChosenTarget) {
    const scene::FrameGeometry g = two_trees_and_a_performer();
    auto spheres = [&](scene::FrameTarget t, int index) {
        scene::CameraFraming f;
        f.target = t;
        f.index = index;
        std::vector<FramedSphere> out;
        add_framed_spheres(g, f, out);
        return out;
    };
    auto max_x = [](const std::vector<FramedSphere>& s) {
        double m = -1e9;
        for (const auto& x : s) m = std::max(m, x.centre.x + x.radius);
        return m;
    };
    EXPECT_NEAR(max_x(spheres(scene::FrameTarget::Trees, -1)), 3.0 + 0.05 * std::sqrt(0.5),
                1e-6);                                            // the leaf
    EXPECT_LT(max_x(spheres(scene::FrameTarget::Tree, 0)), 0.0);  // tree 0 only
    for (const auto& s : spheres(scene::FrameTarget::Performers, -1))
        EXPECT_NEAR(s.centre.y, -2.0, 1e-6);
    EXPECT_GT(spheres(scene::FrameTarget::All, -1).size(),
              spheres(scene::FrameTarget::Trees, -1).size());
}

TEST(SceneCamera, FramesEachFrameOrEvaluatesTheKeys) {
    scene::Scene s;
    s.render.width = 320;
    s.render.height = 180;
    s.camera.position = {0, -6, 1};
    s.camera.look_at = {0, 0, 1};
    s.camera_move.framing.target = scene::FrameTarget::Trees;
    s.camera_move.framing.over = scene::FrameOver::Frame;
    s.camera_move.framing.has_direction = true;
    s.camera_move.framing.margin = 0.1;
    const SceneCamera framed(s, nullptr, nullptr);
    const scene::FrameGeometry g = two_trees_and_a_performer();
    const scene::Camera c = framed.at(0, g);
    std::vector<FramedSphere> spheres;
    add_framed_spheres(g, s.camera_move.framing, spheres);
    std::vector<Vec3> centres;
    for (const auto& sp : spheres) centres.push_back(sp.centre);
    const Extent e = project(c, 320, 180, centres, 0.1);
    EXPECT_GT(e.max_x, 0.75);  // the leaf at x = 3 sits near the right edge
    EXPECT_EQ(framed.at(1, scene::FrameGeometry{}).position, s.camera.position);  // nothing

    scene::Scene keyed = s;
    keyed.camera_move.framing = {};
    keyed.render.fps = 10.0;
    scene::CameraKey k0, k1;
    k0.position = {0, -6, 1};
    k0.look_at = {0, 0, 1};
    k1 = k0;
    k1.time_s = 2.0;
    k1.position = {2, -6, 1};
    keyed.camera_move.keys.keys = {k0, k1};
    const SceneCamera moving(keyed, nullptr, nullptr);
    EXPECT_NEAR(moving.at(10, g).position.x, 1.0, 1e-12);  // frame 10 = 1 s, the midpoint
    EXPECT_EQ(moving.at(40, g).position, k1.position);     // held after the last key
}

}  // namespace
}  // namespace iamatree::pipeline
