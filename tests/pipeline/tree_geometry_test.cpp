#include "pipeline/tree_geometry.h"

#include <gtest/gtest.h>

#include "pipeline/tree_setup.h"

namespace iamatree::pipeline {
namespace {

TEST(TreeGeometry, StateToGeometry) {
    scene::TreeSpec spec;
    spec.name = "x";
    spec.position = Vec3(2, 0, 0);
    spec.trunk_height = 1.2;
    spec.branches.resize(3);
    spec.branches[1].radius_base = 0.04;
    const sim::TreeInfo info = tree_info(spec);
    const sim::TreeParams p = tree_params(spec, 3);
    EXPECT_EQ(p.apex, Vec3(2, 0, 1.2));
    EXPECT_NEAR(glm::length(p.tips[0] - p.apex), spec.branches[0].length, 1e-12);
    EXPECT_EQ(p.leaves.ground_z, 0.0);

    sim::FrameState fs;
    fs.frame = 7;
    fs.time_s = 0.28;
    sim::TreeState ts;
    ts.splines[1] = {Vec3(2, 0, 1.2), Vec3(0, 0, 1), Vec3(2.5, 0, 1.5), Vec3(0, 0, -1.7)};
    sim::LeafState l;
    l.id = 99;
    l.position = Vec3(2.4, 0, 0.5);
    l.size = 0.03;
    l.albedo = Vec3f(0.5f, 0.25f, 0.125f);
    ts.leaves.push_back(l);
    fs.trees.push_back(ts);
    const scene::FrameGeometry g = to_frame_geometry({info}, fs);
    ASSERT_EQ(g.trees.size(), 1u);
    EXPECT_EQ(g.frame, 7);
    EXPECT_EQ(g.trees[0].trunk.p1, Vec3f(2, 0, 1.2f));
    EXPECT_FLOAT_EQ(g.trees[0].trunk.r0, static_cast<float>(spec.trunk_radius_base));
    ASSERT_EQ(g.trees[0].branches.size(), 3u);
    EXPECT_EQ(g.trees[0].branches[1].m1, Vec3f(0, 0, -1.7f));
    EXPECT_FLOAT_EQ(g.trees[0].branches[1].r0, 0.04f);
    ASSERT_EQ(g.leaves.size(), 1u);
    EXPECT_EQ(g.leaves[0].tree, 0);
    EXPECT_EQ(g.leaves[0].id, 99u);
    EXPECT_EQ(g.leaves[0].albedo, Vec3f(0.5f, 0.25f, 0.125f));
}

}  // namespace
}  // namespace iamatree::pipeline
