// Stick-figure performers on the output time base: bones from roles, rigid BVH bones keep their
// lengths, frame f shows the capture at t = f / fps, placement (position, yaw, scale).
#include "pipeline/performer_animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "motion/load_motion.h"
#include "support/test_support.h"

namespace iamatree::pipeline {
namespace {

std::string happy_bvh() { return (test::source_dir() / "motions/happy.bvh").string(); }

scene::PerformerSpec spec_of(const std::string& motion) {
    scene::PerformerSpec s;
    s.motion = motion;
    s.name = "p";
    s.file = std::string("<test>");  // (GCC 12 -Wrestrict false positive on = "...")
    return s;
}

scene::PerformerGeometry frame_of(const PerformerAnimation& a, int f) {
    scene::FrameGeometry g;
    a.add_to(g, f);
    EXPECT_EQ(g.performers.size(), 1u);
    return g.performers.at(0);
}

TEST(PerformerAnimation, BvhBonesFormOneConnectedSkeleton) {
    const motion::Motion m = motion::load_motion(happy_bvh());
    const auto bones = stick_figure_bones(m);
    std::set<int> points;
    for (const auto& [a, b] : bones) {
        EXPECT_NE(a, b);
        points.insert(a);
        points.insert(b);
    }
    // Every chain hangs from the spine: a tree, one bone fewer than joints.
    EXPECT_EQ(bones.size() + 1, points.size());
    EXPECT_GE(bones.size(), 15u);  // spine, head, two arms, two legs
    for (motion::Role r : {motion::Role::Head, motion::Role::LeftHand, motion::Role::RightAnkle})
        EXPECT_TRUE(points.count(m.role(r))) << motion::role_name(r);
}

TEST(PerformerAnimation, FrameFShowsTheCaptureAtFOverFps) {
    const motion::Motion m = motion::load_motion(happy_bvh());  // 200 Hz
    scene::PerformerSpec s = spec_of(happy_bvh());
    s.position = {-1.5, 0.25, 0.0};
    const PerformerAnimation a = PerformerAnimation::load({s}, 25.0);
    EXPECT_EQ(a.frame_count(),
              static_cast<int>(std::floor((m.frame_count - 1) / m.fps * 25.0 + 1e-9)) + 1);
    const auto bones = stick_figure_bones(m);
    const int root =
        m.role(motion::Role::Root) >= 0 ? m.role(motion::Role::Root) : m.role(motion::Role::Pelvis);
    const Vec3 anchor(m.at(0, root).x, m.at(0, root).y, 0.0);
    for (int f : {0, 37, 100, a.frame_count() - 1}) {
        const scene::PerformerGeometry g = frame_of(a, f);
        ASSERT_EQ(g.bones.size(), bones.size());
        const int src = f * 8;  // t = f / 25 s is capture frame 8 f at 200 Hz
        for (std::size_t i = 0; i < bones.size(); ++i) {
            const Vec3 want = s.position + (m.at(src, bones[i].first) - anchor);
            EXPECT_NEAR(g.bones[i].p0.x, want.x, 1e-5) << "frame " << f << " bone " << i;
            EXPECT_NEAR(g.bones[i].p0.y, want.y, 1e-5);
            EXPECT_NEAR(g.bones[i].p0.z, want.z, 1e-5);
            EXPECT_EQ(g.bones[i].radius, 0.02f);
        }
        for (const auto& j : g.joints) EXPECT_EQ(j.radius, 0.035f);
    }
    // Past its end the motion holds its last pose.
    const auto last = frame_of(a, a.frame_count() - 1), later = frame_of(a, a.frame_count() + 50);
    EXPECT_EQ(last.bones.front().p1, later.bones.front().p1);
}

TEST(PerformerAnimation, BvhBoneLengthsAreConstantOverTime) {
    const PerformerAnimation a = PerformerAnimation::load({spec_of(happy_bvh())}, 25.0);
    const scene::PerformerGeometry first = frame_of(a, 0);
    for (int f = 1; f < a.frame_count(); f += 7) {
        const scene::PerformerGeometry g = frame_of(a, f);
        ASSERT_EQ(g.bones.size(), first.bones.size());
        for (std::size_t i = 0; i < g.bones.size(); ++i)
            EXPECT_NEAR(glm::length(g.bones[i].p1 - g.bones[i].p0),
                        glm::length(first.bones[i].p1 - first.bones[i].p0), 2e-3)
                << "frame " << f << " bone " << i;
    }
}

TEST(PerformerAnimation, YawAndScaleTurnAboutTheAnchor) {
    const PerformerAnimation plain = PerformerAnimation::load({spec_of(happy_bvh())}, 25.0);
    scene::PerformerSpec s = spec_of(happy_bvh());
    s.position = {2.0, 1.0, 0.0};
    s.yaw_deg = 90.0;
    s.scale = 0.5;
    s.bone_radius = 0.01;
    const PerformerAnimation turned = PerformerAnimation::load({s}, 25.0);
    const auto a = frame_of(plain, 10), b = frame_of(turned, 10);
    ASSERT_EQ(a.bones.size(), b.bones.size());
    for (std::size_t i = 0; i < a.bones.size(); ++i) {
        // plain = (x, y, z) about the origin; turned = (2, 1, 0) + 0.5 (-y, x, z).
        const Vec3f p = a.bones[i].p1, q = b.bones[i].p1;
        EXPECT_NEAR(q.x, 2.0f - 0.5f * p.y, 1e-5f);
        EXPECT_NEAR(q.y, 1.0f + 0.5f * p.x, 1e-5f);
        EXPECT_NEAR(q.z, 0.5f * p.z, 1e-5f);
        EXPECT_EQ(b.bones[i].radius, 0.01f);
    }
}

TEST(PerformerAnimation, BadLoadOptionsNameTheSceneLine) {
    scene::PerformerSpec s = spec_of(happy_bvh());
    s.file = "scene.toml";
    s.options.file = "scene.toml";
    s.options.section = "performer[0]";
    s.options.values = {{"units", "furlongs", 0.0, 7}};
    try {
        PerformerAnimation::load({s}, 25.0);
        FAIL() << "bad units accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("scene.toml:7"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("furlongs"), std::string::npos) << e.what();
    }
    s.options.values = {{"units", "cm", 0.0, 7}, {"up_axis", "y", 0.0, 8}};  // the demo's own
    EXPECT_EQ(PerformerAnimation::load({s}, 25.0).frame_count(),
              PerformerAnimation::load({spec_of(happy_bvh())}, 25.0).frame_count());
}

TEST(PerformerAnimation, C3dMarkerSetsGiveAStickFigure) {
    IAT_REQUIRE_SHARED(c3d, "motions/c3d/Qualisys.c3d");  // the qualisys-pyomeca marker set
    const motion::Motion m = motion::load_motion(c3d.string());
    const auto bones = stick_figure_bones(m);
    std::set<int> points;
    for (const auto& [a, b] : bones) points.insert({a, b});
    EXPECT_EQ(bones.size() + 1, points.size());
    EXPECT_GE(bones.size(), 15u);
    const PerformerAnimation a = PerformerAnimation::load({spec_of(c3d.string())}, 25.0);
    EXPECT_GT(a.frame_count(), 1);
    std::size_t drawn = 0;
    for (int f = 0; f < a.frame_count(); ++f) drawn += frame_of(a, f).bones.size();
    EXPECT_GT(drawn, bones.size() * static_cast<std::size_t>(a.frame_count()) / 2);
}

}  // namespace
}  // namespace iamatree::pipeline
