// [[performer]] tables: defaults, validation with file:line, the scene reader's section, and
// the stick-figure mesh (scene/performer_mesh.h).
#include "scene/performer_spec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "scene/performer_mesh.h"
#include "scene/scene.h"
#include "scene/section_fixture.h"
#include "support/test_support.h"

namespace iamatree::scene {
namespace {

struct Fixture : test_support::SectionFixture<PerformerSpec> {
    Fixture() : SectionFixture("performer", parse_performer_spec) {}
};

TEST(PerformerSpec, MinimalPerformerGetsTheDefaults) {
    Fixture f;
    const PerformerSpec s = f.parse("[[performer]]\nmotion = \"m.bvh\"\n");
    EXPECT_EQ(s.name, "m");
    EXPECT_EQ(s.motion, (f.dir / "m.bvh").lexically_normal().string());
    EXPECT_EQ(s.position, Vec3(0.0));
    EXPECT_EQ(s.yaw_deg, 0.0);
    EXPECT_EQ(s.scale, 1.0);
    EXPECT_EQ(s.bone_radius, 0.02);
    EXPECT_EQ(s.joint_radius, 0.035);
    EXPECT_EQ(s.material, "performer");
    EXPECT_TRUE(s.options.values.empty());
    EXPECT_EQ(s.source_line, 1);
}

TEST(PerformerSpec, ReadsEveryKey) {
    Fixture f;
    const PerformerSpec s = f.parse(
        "[[performer]]\nmotion = \"m.bvh\"\nname = \"p\"\nposition = [-1.5, 0.5, 0.1]\n"
        "yaw_deg = 90\nscale = 0.5\nbone_radius = 0.01\njoint_radius = 0.0\nmaterial = \"bark\"\n"
        "units = \"cm\"\nup_axis = \"y\"\n");
    EXPECT_EQ(s.name, "p");
    EXPECT_EQ(s.position, Vec3(-1.5, 0.5, 0.1));
    EXPECT_EQ(s.yaw_deg, 90.0);
    EXPECT_EQ(s.scale, 0.5);
    EXPECT_EQ(s.bone_radius, 0.01);
    EXPECT_EQ(s.joint_radius, 0.0);
    EXPECT_EQ(s.material, "bark");
    ASSERT_NE(s.options.find("units"), nullptr);
    EXPECT_EQ(s.options.find("units")->text, "cm");
    EXPECT_EQ(s.options.find("units")->line, 10);
    ASSERT_NE(s.options.find("up_axis"), nullptr);
    EXPECT_EQ(s.options.find("up_axis")->text, "y");
}

TEST(PerformerSpec, BadKeysAndValuesNameTheLine) {
    Fixture f;
    EXPECT_NE(f.error("[[performer]]\nmotion = \"m.bvh\"\nbone_radios = 0.1\n").find("s.toml:3"),
              std::string::npos);
    EXPECT_NE(f.error("[[performer]]\nmotion = \"m.bvh\"\n\nscale = 0\n").find("s.toml:4"),
              std::string::npos);
    EXPECT_NE(f.error("[[performer]]\nmotion = \"m.bvh\"\nbone_radius = -1\n").find("s.toml:3"),
              std::string::npos);
    EXPECT_NE(f.error("[[performer]]\nmotion = \"m.bvh\"\nposition = [1, 2]\n").find("s.toml:3"),
              std::string::npos);
    EXPECT_NE(f.error("[[performer]]\nmotion = \"m.bvh\"\nmaterial = \"\"\n").find("s.toml:3"),
              std::string::npos);
    const std::string missing = f.error("[[performer]]\n\nmotion = \"nope.bvh\"\n");
    EXPECT_NE(missing.find("s.toml:3"), std::string::npos) << missing;
    EXPECT_NE(missing.find("file not found"), std::string::npos) << missing;
    EXPECT_NE(f.error("[[performer]]\nname = \"x\"\n").find("motion"), std::string::npos);
}

TEST(PerformerSpec, SceneReaderLoadsPerformersAndTheirMaterial) {
    Fixture f;
    const auto scene_file = f.dir / "scene.toml";
    std::ofstream(scene_file) << "[[performer]]\nmotion = \"m.bvh\"\n[[performer]]\n"
                                 "motion = \"m.bvh\"\nmaterial = \"bark\"\n";
    const Scene s = load_scene(scene_file.string());
    ASSERT_EQ(s.performers.size(), 2u);
    EXPECT_EQ(s.performers[1].source_line, 3);
    EXPECT_GE(s.material_index("performer"), 0);  // the embedded materials/performer.toml
    EXPECT_GE(s.material_index("bark"), 0);
    EXPECT_TRUE(s.trees.empty());
    // -D reaches performer keys like tree keys.
    const Scene d = load_scene(scene_file.string(), {"performer[0].scale=2"});
    EXPECT_EQ(d.performers[0].scale, 2.0);
}

TEST(PerformerSpec, SceneReaderRejectsAnUnknownMaterial) {
    Fixture f;
    const auto scene_file = f.dir / "scene.toml";
    std::ofstream(scene_file) << "[[performer]]\nmotion = \"m.bvh\"\nmaterial = \"chrome\"\n";
    try {
        load_scene(scene_file.string());
        FAIL() << "an unknown material was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("chrome"), std::string::npos) << e.what();
    }
}

TEST(PerformerMesh, SpheresAndBonesAreClosedAndOutwardFacing) {
    PerformerGeometry p;
    p.bones.push_back({{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 0.02f});
    p.bones.push_back({{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, 0.02f});  // zero length: skipped
    p.joints.push_back({{0.5f, 0.0f, 1.0f}, 0.05f});
    p.joints.push_back({{0.5f, 0.0f, 1.0f}, 0.0f});  // radius 0: skipped
    Mesh with_bone, sphere_only;
    tessellate_performer(p, TessellationOptions{}, with_bone);
    tessellate_sphere(p.joints[0], 12, sphere_only);
    Mesh bone_only;
    tessellate_trunk({p.bones[0].p0, p.bones[0].p1, 0.02f, 0.02f}, TessellationOptions{},
                     bone_only);
    EXPECT_EQ(with_bone.triangles.size(),
              sphere_only.triangles.size() + bone_only.triangles.size());
    // A UV sphere of 12 slices and 6 stacks: 2·12 pole triangles + 2·12·4 others.
    EXPECT_EQ(sphere_only.triangles.size(), 24u + 96u);
    const Vec3f c = p.joints[0].centre;
    for (const auto& t : sphere_only.triangles) {
        const Vec3f a = sphere_only.positions[t.x], b = sphere_only.positions[t.y],
                    d = sphere_only.positions[t.z];
        const Vec3f n = glm::cross(b - a, d - a);
        ASSERT_GT(glm::length(n), 0.0f);                       // no degenerate triangle
        EXPECT_GT(glm::dot(n, (a + b + d) / 3.0f - c), 0.0f);  // counter-clockwise from outside
    }
    for (std::size_t i = 0; i < sphere_only.positions.size(); ++i)
        EXPECT_NEAR(glm::length(sphere_only.positions[i] - c), 0.05f, 1e-6f);
}

}  // namespace
}  // namespace iamatree::scene
