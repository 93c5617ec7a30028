// Motion blur from the simulation: recording the shutter's states leaves every frame's own state
// untouched (the cache and sharp renders are unchanged), the instants are the simulation's own
// states (compared with a denser sampling of the same run), and the blur reaches FrameGeometry.
#include "pipeline/shutter_states.h"

#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/scene_animation.h"
#include "scene/scene.h"
#include "sim/cache.h"
#include "sim/frame_compare.h"
#include "support/test_support.h"

namespace iamatree::pipeline {
namespace {

std::vector<scene::TreeSpec> one_tree(const std::filesystem::path& motion) {
    const auto dir = test::temp_dir();
    std::ofstream(dir / "s.toml") << "[[tree]]\nname = \"t\"\nmotion = \"" << motion.string()
                                  << "\"\n";
    return scene::load_scene((dir / "s.toml").string()).trees;
}

void expect_same_tree(const sim::TreeState& a, const sim::TreeState& b, const std::string& what) {
    for (std::size_t i = 0; i < a.splines.size(); ++i) {
        EXPECT_EQ(a.splines[i].p1, b.splines[i].p1) << what;
        EXPECT_EQ(a.splines[i].m1, b.splines[i].m1) << what;
    }
    EXPECT_EQ(a.particles, b.particles) << what;
}

TEST(ShutterStates, InstantsAreCentredOnTheFrameAndSpanTheShutter) {
    const std::vector<double> s = shutter_instants(80, 200.0, 25.0, 0.5);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_DOUBLE_EQ(s[0], 78.0);  // 0.5 frame = 4 steps, half before and half after
    EXPECT_DOUBLE_EQ(s[1], 80.0);
    EXPECT_DOUBLE_EQ(s[2], 82.0);
    const std::vector<double> odd = shutter_instants(10, 200.0, 30.0, 0.3, 2);
    EXPECT_NEAR(odd[1] - odd[0], 0.3 * 200.0 / 30.0, 1e-12);
    EXPECT_NEAR(0.5 * (odd[0] + odd[1]), 10.0, 1e-12);
}

TEST(ShutterStates, BlendIsLinearBetweenTwoStates) {
    sim::TreeState a, b;
    a.splines[1].p1 = Vec3(1.0, 2.0, 3.0);
    b.splines[1].p1 = Vec3(3.0, 2.0, -1.0);
    a.particles[2] = Vec3(0.0);
    b.particles[2] = Vec3(4.0);
    const sim::TreeState m = blend(a, b, 0.25);
    EXPECT_EQ(m.splines[1].p1, Vec3(1.5, 2.0, 2.0));
    EXPECT_EQ(m.particles[2], Vec3(1.0));
}

AnimationOptions at(double fps, double shutter) {
    AnimationOptions o;
    o.fps = fps;
    o.shutter = shutter;
    return o;
}

TEST(ShutterStates, FrameStatesUnchangedAndInstantsAreTheSimulationsOwn) {
    IAT_REQUIRE_SHARED(motion, "motions/bandai/dataset-1_bye_happy_001.bvh");
    const auto trees = one_tree(motion);
    const SceneAnimation sharp = SceneAnimation::simulate(trees, at(25.0, 0.0));
    const SceneAnimation blurred = SceneAnimation::simulate(trees, at(25.0, 0.5));
    // 100 fps samples steps 2g: frame f's shutter open/close at 25 fps (steps 8f ∓ 2) are
    // frames 4f ∓ 1 there.
    const SceneAnimation dense = SceneAnimation::simulate(trees, at(100.0, 0.0));
    ASSERT_EQ(sharp.frame_count(), blurred.frame_count());
    // Recording the shutter leaves every frame's own state (trees and live leaves) as it was.
    for (int f = 0; f < sharp.frame_count(); f += 7)
        sim::expect_identical(blurred.state(f), sharp.state(f));
    // The cache keeps the shutter states, bit for bit, and the shutter they were made for.
    const auto dir = test::temp_dir();
    blurred.write_cache((dir / "b.cache").string());
    const SceneAnimation read = SceneAnimation::read_cache((dir / "b.cache").string());
    EXPECT_EQ(read.shutter(), blurred.shutter());
    for (int f = 0; f < blurred.frame_count(); f += 11) {
        const sim::FrameState a = blurred.state(f), b = read.state(f);
        ASSERT_EQ(a.shutter.size(), b.shutter.size());
        for (std::size_t k = 0; k < a.shutter.size(); ++k) {
            sim::expect_same_bits(a.shutter[k].time_s, b.shutter[k].time_s, "instant time");
            for (std::size_t i = 0; i < a.shutter[k].trees.size(); ++i)
                sim::expect_identical(a.shutter[k].trees[i], b.shutter[k].trees[i]);
        }
    }
    for (int f = 1; f + 1 < sharp.frame_count(); f += 37) {
        const sim::FrameState& s = blurred.state(f);
        ASSERT_EQ(s.shutter.size(), static_cast<std::size_t>(kShutterTimeSteps));
        EXPECT_NEAR(s.shutter.front().time_s, s.time_s - 0.01, 1e-12);
        EXPECT_NEAR(s.shutter.back().time_s, s.time_s + 0.01, 1e-12);
        expect_same_tree(s.shutter[0].trees[0], dense.state(4 * f - 1).trees[0], "open");
        expect_same_tree(s.shutter[1].trees[0], sharp.state(f).trees[0], "middle");
        expect_same_tree(s.shutter[2].trees[0], dense.state(4 * f + 1).trees[0], "close");
        const scene::FrameGeometry g = blurred.frame_geometry(f);
        EXPECT_TRUE(g.motion_blurred());
        ASSERT_EQ(g.tree_steps.size(), 3u);
        EXPECT_EQ(g.tree_steps[1][0].branches[0].p1,
                  sharp.frame_geometry(f).trees[0].branches[0].p1);
        EXPECT_FALSE(sharp.frame_geometry(f).motion_blurred());
    }
}

}  // namespace
}  // namespace iamatree::pipeline
