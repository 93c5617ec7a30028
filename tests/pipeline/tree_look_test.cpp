// The numbers behind the paper's Figures 11–13 (pipeline/tree_look.h) on hand-made states.
#include "pipeline/tree_look.h"

#include <gtest/gtest.h>

#include <cmath>

namespace iamatree::pipeline {
namespace {

sim::TreeState tree_with_tips(double radius) {
    sim::TreeState t;
    for (int b = 0; b < sim::kBranchCount; ++b) {
        const double a = 2.0 * kPi * b / 3.0;
        t.particles[sim::kTip0 + b] = Vec3(radius * std::cos(a), radius * std::sin(a), 1.2);
        t.velocities[sim::kTip0 + b] = Vec3(0.0, 0.3, 0.4);
    }
    return t;
}

sim::LeafState leaf(Vec3f albedo) {
    sim::LeafState l;
    l.albedo = albedo;
    return l;
}

TEST(TreeLook, BranchQuantities) {
    sim::TreeState t = tree_with_tips(0.4);
    t.splines[0].m1.z = -1.0;
    t.splines[1].m1.z = -2.0;
    t.splines[2].m1.z = -1.5;
    t.controls.spring_factor = 0.07;
    EXPECT_NEAR(*look_value(t, LookQuantity::TipSpread), 0.4, 1e-12);
    EXPECT_NEAR(*look_value(t, LookQuantity::TipSpeed), 0.5, 1e-12);
    EXPECT_NEAR(*look_value(t, LookQuantity::BranchM1z), 1.5, 1e-12);
    EXPECT_DOUBLE_EQ(*look_value(t, LookQuantity::SpringFactor), 0.07);
    EXPECT_EQ(look_unit(LookQuantity::TipSpread), "m");
}

TEST(TreeLook, LeafColourNeedsEnoughLeaves) {
    sim::TreeState t;
    for (std::size_t i = 0; i + 1 < kMinLeavesForLook; ++i)
        t.leaves.push_back(leaf({0.2f, 0.4f, 0.1f}));
    EXPECT_FALSE(look_value(t, LookQuantity::LeafLightness));
    EXPECT_FALSE(look_value(t, LookQuantity::LeafHueSpread));
    t.leaves.push_back(leaf({0.2f, 0.4f, 0.1f}));
    EXPECT_NEAR(*look_value(t, LookQuantity::LeafHueSpread), 0.0, 1e-4);  // one colour
    // Mid grey (Y = 0.18) has L* = 49.5; brighter leaves, higher L*.
    sim::TreeState grey;
    for (int i = 0; i < 6; ++i) grey.leaves.push_back(leaf({0.18f, 0.18f, 0.18f}));
    EXPECT_NEAR(*look_value(grey, LookQuantity::LeafLightness), 49.5, 0.1);
    sim::TreeState light = grey;
    for (auto& l : light.leaves) l.albedo = {0.4f, 0.4f, 0.4f};
    EXPECT_GT(*look_value(light, LookQuantity::LeafLightness), 65.0);
}

TEST(TreeLook, HueSpreadGrowsWithTheHues) {
    sim::TreeState narrow, wide;
    for (int i = 0; i < 6; ++i) {
        narrow.leaves.push_back(
            leaf(i % 2 ? Vec3f{0.30f, 0.40f, 0.10f} : Vec3f{0.25f, 0.40f, 0.10f}));
        wide.leaves.push_back(
            leaf(i % 2 ? Vec3f{0.45f, 0.20f, 0.05f} : Vec3f{0.10f, 0.40f, 0.15f}));
    }
    const double n = *look_value(narrow, LookQuantity::LeafHueSpread);
    const double w = *look_value(wide, LookQuantity::LeafHueSpread);
    EXPECT_GT(n, 0.5);
    EXPECT_GT(w, 4.0 * n);
}

TEST(TreeLook, ContrastShareCountsFramesWhereBothAreDefined) {
    std::vector<sim::FrameRecord> frames;
    for (int k = 0; k < 4; ++k) {
        sim::FrameRecord f;
        f.frame = k;
        f.trees = {tree_with_tips(k < 3 ? 0.5 : 0.1), tree_with_tips(0.3)};
        f.births.resize(2);  // no leaves
        frames.push_back(f);
    }
    const SceneAnimation anim(25.0, 200.0, std::vector<sim::TreeInfo>(2), frames);
    const ContrastShare s = contrast_share(anim, 0, 1, LookQuantity::TipSpread);
    EXPECT_EQ(s.frames, 4);
    EXPECT_DOUBLE_EQ(s.fraction, 0.75);
    EXPECT_NEAR(s.mean_difference, (3 * 0.2 - 0.2) / 4.0, 1e-12);
    EXPECT_EQ(contrast_share(anim, 0, 1, LookQuantity::LeafLightness).frames, 0);  // no leaves
}

}  // namespace
}  // namespace iamatree::pipeline
