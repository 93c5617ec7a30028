// Roles by name aliases (CMU, Bandai _L/_R, Mixamo-like, lshoulder/lcollar), by hierarchy
// shape, and from an override file.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "bvh_test_util.h"
#include "core/error.h"
#include "motion/bvh_motion.h"
#include "motion/role_map.h"
#include "support/test_support.h"

namespace iamatree::motion {
namespace {

std::string point_for(const Motion& m, Role r) { return m.has(r) ? m.point_names[m.role(r)] : "-"; }

TEST(BvhRoles, SplitJointName) {
    EXPECT_EQ(split_joint_name("Shoulder_L").side, 'L');
    EXPECT_EQ(split_joint_name("Shoulder_L").base, "shoulder");
    EXPECT_EQ(split_joint_name("mixamorig:LeftUpLeg").base, "upleg");
    EXPECT_EQ(split_joint_name("mixamorig:LeftUpLeg").side, 'L');
    EXPECT_EQ(split_joint_name("rhand").side, 'R');
    EXPECT_EQ(split_joint_name("rhand").base, "hand");
    EXPECT_EQ(split_joint_name("Hips").side, 0);
    EXPECT_EQ(split_joint_name("root").side, 0);  // not "r" + "oot"
    EXPECT_EQ(split_joint_name("Bip01 L Thigh").base, "thigh");
    EXPECT_EQ(split_joint_name("Bip01 L Thigh").side, 'L');
}

TEST(BvhRoles, CmuLikeNames) {
    const Motion m = bvh_to_motion(parse_bvh(testing::humanoid_bvh(2), "h.bvh"), {});
    EXPECT_EQ(point_for(m, Role::Root), "Hips");
    EXPECT_EQ(point_for(m, Role::Pelvis), "Hips");
    EXPECT_EQ(point_for(m, Role::Spine), "Spine");
    EXPECT_EQ(point_for(m, Role::Chest), "Spine1");
    EXPECT_EQ(point_for(m, Role::Neck), "Neck");
    EXPECT_EQ(point_for(m, Role::HeadTop), "Head_end");
    EXPECT_EQ(point_for(m, Role::LeftClavicle), "LeftShoulder");
    EXPECT_EQ(point_for(m, Role::LeftShoulder), "LeftArm");
    EXPECT_EQ(point_for(m, Role::LeftElbow), "LeftForeArm");
    EXPECT_EQ(point_for(m, Role::RightHand), "RightHand");
    EXPECT_EQ(point_for(m, Role::RightHandTip), "RightHand_end");
    EXPECT_EQ(point_for(m, Role::LeftHip), "LeftUpLeg");
    EXPECT_EQ(point_for(m, Role::LeftKnee), "LeftLeg");
    EXPECT_EQ(point_for(m, Role::LeftAnkle), "LeftFoot");
    EXPECT_EQ(point_for(m, Role::LeftToe), "LeftToeBase");
    EXPECT_EQ(point_for(m, Role::LeftToeTip), "LeftToeBase_end");
}

std::string renamed(std::string s, const std::vector<std::pair<std::string, std::string>>& map) {
    for (const auto& [from, to] : map)
        s = std::regex_replace(s, std::regex("\\b" + from + "\\b"), to);
    return s;
}

TEST(BvhRoles, ShapeFallbackForUnknownNames) {
    // Every name replaced by a meaningless one: roles come from the hierarchy shape, left/right
    // from the toes' forward direction.
    const std::vector<std::pair<std::string, std::string>> map = {
        {"Hips", "j0"},         {"LeftUpLeg", "j1"},     {"LeftLeg", "j2"},
        {"LeftFoot", "j3"},     {"LeftToeBase", "j4"},   {"RightUpLeg", "j5"},
        {"RightLeg", "j6"},     {"RightFoot", "j7"},     {"RightToeBase", "j8"},
        {"Spine", "j9"},        {"Spine1", "j10"},       {"Neck", "j11"},
        {"Head", "j12"},        {"LeftShoulder", "j13"}, {"LeftArm", "j14"},
        {"LeftForeArm", "j15"}, {"LeftHand", "j16"},     {"RightShoulder", "j17"},
        {"RightArm", "j18"},    {"RightForeArm", "j19"}, {"RightHand", "j20"}};
    const Motion m = bvh_to_motion(parse_bvh(renamed(testing::humanoid_bvh(2), map), "s.bvh"), {});
    EXPECT_EQ(point_for(m, Role::Pelvis), "j0");
    EXPECT_EQ(point_for(m, Role::Neck), "j11");
    EXPECT_EQ(point_for(m, Role::Head), "j12");
    EXPECT_EQ(point_for(m, Role::LeftShoulder), "j14");
    EXPECT_EQ(point_for(m, Role::LeftHand), "j16");
    EXPECT_EQ(point_for(m, Role::RightHand), "j20");
    EXPECT_EQ(point_for(m, Role::LeftHip), "j1");
    EXPECT_EQ(point_for(m, Role::RightAnkle), "j7");
    EXPECT_EQ(point_for(m, Role::LeftToe), "j4");
}

TEST(BvhRoles, OverrideFile) {
    const auto dir = test::temp_dir();
    const auto file = dir / "roles.toml";
    std::ofstream(file) << "[roles]\nhead = \"Neck\"\nneck = \"Spine1\"\nhead_top = \"\"\n";
    LoadOptions o;
    o.roles_file = file.string();
    const Motion m = bvh_to_motion(parse_bvh(testing::humanoid_bvh(2), "h.bvh"), o);
    EXPECT_EQ(point_for(m, Role::Head), "Neck");
    EXPECT_EQ(point_for(m, Role::Neck), "Spine1");
    EXPECT_FALSE(m.has(Role::HeadTop));

    std::ofstream(file) << "[roles]\nhed = \"Neck\"\n";
    try {
        bvh_to_motion(parse_bvh(testing::humanoid_bvh(2), "h.bvh"), o);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("roles.toml:2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("unknown role 'hed'"), std::string::npos) << e.what();
    }
    std::ofstream(file) << "[roles]\nhead = \"Nope\"\n";
    EXPECT_THROW(bvh_to_motion(parse_bvh(testing::humanoid_bvh(2), "h.bvh"), o), Error);
}

}  // namespace
}  // namespace iamatree::motion
