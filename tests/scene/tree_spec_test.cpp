#include "scene/tree_spec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "scene/section_fixture.h"
#include "support/test_support.h"

namespace iamatree::scene {
namespace {

struct Fixture : test_support::SectionFixture<TreeSpec> {
    Fixture() : SectionFixture("tree", parse_tree_spec) {}
};

TEST(TreeSpec, MinimalTreeGetsTheDefaults) {
    Fixture f;
    const TreeSpec s = f.parse("[[tree]]\nmotion = \"m.bvh\"\n");
    EXPECT_EQ(s.name, "m");
    EXPECT_EQ(s.motion, (f.dir / "m.bvh").lexically_normal().string());
    EXPECT_TRUE(s.calibration.is_scene());
    EXPECT_EQ(s.mapping, "");
    EXPECT_EQ(s.palette, "");
    ASSERT_EQ(s.branches.size(), 3u);
    for (const auto& b : s.branches) EXPECT_NEAR(glm::length(b.direction), 1.0, 1e-12);
    EXPECT_EQ(s.source_line, 1);
}

TEST(TreeSpec, EveryKey) {
    Fixture f;
    const TreeSpec s = f.parse(R"([[tree]]
name = "sad"
motion = "m.bvh"
position = [1, 2, 0]
seed = 42
bark_material = "b2"
leaf_material = "l2"
[tree.trunk]
height = 1.5
radius_base = 0.1
radius_top = 0.05
[[tree.branch]]
direction = [2, 0, 0]
length = 0.5
radius_base = 0.03
radius_tip = 0.01
[[tree.branch]]
direction = [0, 1, 1]
[[tree.branch]]
direction = [0, -1, 1]
[tree.leaves]
rate_max = 50
birth_radius = 0.1
size = 0.04
lifetime_s = 2.5
)");
    EXPECT_EQ(s.name, "sad");
    EXPECT_EQ(s.seed, 42u);
    EXPECT_EQ(s.position, Vec3(1, 2, 0));
    EXPECT_DOUBLE_EQ(s.trunk_height, 1.5);
    EXPECT_EQ(s.branches[0].direction, Vec3(1, 0, 0));
    EXPECT_DOUBLE_EQ(s.branches[0].length, 0.5);
    EXPECT_DOUBLE_EQ(s.leaves.rate_max, 50.0);
    EXPECT_DOUBLE_EQ(s.leaves.lifetime_s, 2.5);
    EXPECT_EQ(s.bark_material, "b2");
}

TEST(TreeSpec, BadTablesAreErrorsWithFileAndLine) {
    Fixture f;
    auto has = [&](const std::string& text, const std::string& what) {
        const std::string e = f.error(text);
        EXPECT_NE(e.find(what), std::string::npos) << "got: " << e;
    };
    has("[[tree]]\nmotion = \"m.bvh\"\ncolour = 3\n", "s.toml:3");
    has("[[tree]]\nmotion = \"missing.bvh\"\n", "s.toml:2");
    has("[[tree]]\nname = \"x\"\n", "motion");
    has("[[tree]]\nmotion = \"m.bvh\"\n[tree.trunk]\nheight = -1\n", "s.toml:4");
    has("[[tree]]\nmotion = \"m.bvh\"\n[[tree.branch]]\nlength = 0.5\n", "exactly 3");
    has("[[tree]]\nmotion = \"m.bvh\"\n[tree.leaves]\nrate = 5\n", "s.toml:4");
    has("[[tree]]\nmotion = \"m.bvh\"\n[tree.leaves]\nlifetime_s = 100\n", "out of range");
    has("[[tree]]\nmotion = \"m.bvh\"\nseed = -1\n", "s.toml:3");
    has("[[tree]]\nmotion = \"m.bvh\"\ncalibration = \"nope.json\"\n", "s.toml:3");
    has("[[tree]]\nmotion = \"m.bvh\"\n[[tree.branch]]\ndirection = [0, 0, "
        "0]\n[[tree.branch]]\n[[tree.branch]]\n",
        "zero vector");
    has("[[tree]]\nmotion = \"m.bvh\"\n[tree.trunk]\nheight = 0.1\n[[tree.branch]]\ndirection = "
        "[1, 0, -1]\n"
        "[[tree.branch]]\n[[tree.branch]]\n",
        "below the ground");
}

}  // namespace
}  // namespace iamatree::scene
