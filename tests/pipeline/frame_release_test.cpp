// AnimationOptions::first/last_read_frame and each_frame (sim/record_release.h): a render of the
// frames [F, L] frees the other records while simulating, yet every frame in [F, L] is the full
// simulation's, bit for bit (tree and shutter states, leaves); each_frame sees every frame's
// geometry, in order, as frame_geometry gives it. On the demo motions of the repository.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "pipeline/scene_animation.h"
#include "scene/scene.h"
#include "sim/frame_compare.h"
#include "support/test_support.h"

namespace iamatree::pipeline {
namespace {

std::vector<scene::TreeSpec> demo_trees() {
    const auto dir = test::temp_dir();
    const auto motions = test::source_dir() / "motions";
    std::ofstream(dir / "s.toml") << "[[tree]]\nmotion = \"" << (motions / "happy.bvh").string()
                                  << "\"\n[tree.leaves]\nrate_max = 400\n[[tree]]\nmotion = \""
                                  << (motions / "sad.bvh").string() << "\"\nposition = [2, 0, 0]\n";
    return scene::load_scene((dir / "s.toml").string()).trees;
}

void expect_same_shutter(const sim::FrameState& a, const sim::FrameState& b) {
    ASSERT_EQ(a.shutter.size(), b.shutter.size());
    for (std::size_t k = 0; k < a.shutter.size(); ++k) {
        EXPECT_EQ(a.shutter[k].time_s, b.shutter[k].time_s);
        ASSERT_EQ(a.shutter[k].trees.size(), b.shutter[k].trees.size());
        for (std::size_t t = 0; t < a.shutter[k].trees.size(); ++t)
            sim::expect_identical(a.shutter[k].trees[t], b.shutter[k].trees[t]);
    }
}

TEST(FrameRelease, FramesFromTheFirstReadOneAreTheFullSimulations) {
    const auto trees = demo_trees();
    AnimationOptions whole;
    whole.shutter = 0.5;
    const SceneAnimation full = SceneAnimation::simulate(trees, whole);
    const int n = full.frame_count();
    ASSERT_GT(n, 100);
    const int first = n / 2, last = n * 3 / 4;
    AnimationOptions from = whole;
    from.first_read_frame = first;
    from.last_read_frame = last;
    std::vector<int> seen;
    std::vector<std::size_t> seen_leaves;
    from.each_frame = [&](int f, scene::FrameGeometry& g) {
        seen.push_back(f);
        seen_leaves.push_back(g.leaves.size());
    };
    const SceneAnimation released = SceneAnimation::simulate(trees, from);
    EXPECT_EQ(released.frame_count(), n);
    ASSERT_GT(full.state(first).trees[0].leaves.size(), 10u);
    for (int f : {first, first + 1, (first + last) / 2, last}) {
        const sim::FrameState a = full.state(f), b = released.state(f);
        sim::expect_identical(a, b);
        expect_same_shutter(a, b);
    }
    EXPECT_THROW(released.state(first - 1), Error);  // freed
    EXPECT_THROW(released.state(last + 1), Error);
    EXPECT_THROW(released.write_cache((test::temp_dir() / "c.cache").string()), Error);
    ASSERT_EQ(seen.size(), static_cast<std::size_t>(n));
    for (int f = 0; f < n; ++f) {
        EXPECT_EQ(seen[static_cast<std::size_t>(f)], f);
        EXPECT_EQ(seen_leaves[static_cast<std::size_t>(f)], full.frame_geometry(f).leaves.size())
            << "frame " << f;
    }
}

}  // namespace
}  // namespace iamatree::pipeline
