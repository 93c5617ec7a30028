// Forward kinematics: rotation order from channel order, position channels replace OFFSETs,
// Y-up -> Z-up, and the check values of ../shared/motions/README.md §1.1.
#include <gtest/gtest.h>

#include <cmath>

#include "bvh_test_util.h"
#include "motion/bvh_motion.h"
#include "motion/forward_kinematics.h"
#include "motion/load_motion.h"
#include "motion/units.h"
#include "support/test_support.h"

namespace iamatree::motion {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

std::string two_joint(const std::string& channels, const std::string& values) {
    return "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS " + channels +
           "\nJOINT B\n{\nOFFSET 1 0 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n}\nMOTION\nFrames: "
           "1\nFrame Time: 0.01\n" +
           values + "\n";
}

TEST(BvhFk, RotationOrderIsChannelOrderIntrinsic) {
    // R = Rz(90) * Rx(90): B's offset (1,0,0) -> Rz*Rx*(1,0,0) = Rz*(1,0,0) = (0,1,0);
    // end (1,1,0) local -> B + Rz*Rx*(0,1,0) = B + Rz*(0,0,1) = (0,1,1).
    BvhFile zx = parse_bvh(two_joint("2 Zrotation Xrotation", "90 90"), "zx.bvh");
    std::vector<Vec3> p(zx.joints.size());
    bvh_frame_positions(zx, 0, p.data());
    expect_near(p[1], Vec3(0, 1, 0), 1e-12);
    expect_near(p[2], Vec3(0, 1, 1), 1e-12);
    // Reversed order R = Rx(90) * Rz(90): (1,0,0) -> Rx*(0,1,0) = (0,0,1); (0,1,0) -> Rx*(-1,0,0).
    BvhFile xz = parse_bvh(two_joint("2 Xrotation Zrotation", "90 90"), "xz.bvh");
    bvh_frame_positions(xz, 0, p.data());
    expect_near(p[1], Vec3(0, 0, 1), 1e-12);
    expect_near(p[2], Vec3(-1, 0, 1), 1e-12);
}

TEST(BvhFk, PositionChannelsReplaceOffsetComponents) {
    const std::string s =
        "HIERARCHY\nROOT A\n{\nOFFSET 5 5 5\nCHANNELS 2 Yposition Xposition\nJOINT B\n{\nOFFSET 1 "
        "0 0\n"
        "CHANNELS 1 Zposition\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n}\nMOTION\nFrames: 1\nFrame Time: "
        "0.01\n"
        "2 3 4\n";
    BvhFile b = parse_bvh(s, "p.bvh");
    std::vector<Vec3> p(b.joints.size());
    bvh_frame_positions(b, 0, p.data());
    expect_near(p[0], Vec3(3, 2, 5), 1e-12);  // x from Xposition, y from Yposition, z = OFFSET
    expect_near(p[1], Vec3(4, 2, 9), 1e-12);  // B local (1, 0, 4)
    bvh_frame_positions(b, -1, p.data());     // rest pose: OFFSETs only
    expect_near(p[1], Vec3(6, 5, 5), 1e-12);
}

TEST(BvhFk, HumanoidIsZUpMetresAndUpright) {
    const Motion m = bvh_to_motion(parse_bvh(testing::humanoid_bvh(2), "h.bvh"), {});
    EXPECT_EQ(m.units_in, "cm");
    EXPECT_EQ(m.up_axis_in, "y");
    const int head = m.role(Role::Head);
    ASSERT_GE(head, 0);
    // Head at (0, 95 + 10 + 20 + 20 + 10, 0) cm Y-up -> (0, 0, 1.55) m Z-up.
    expect_near(m.at(0, head), Vec3(0, 0, 1.55), 1e-9);
    // Toe tip (0, 95-5-42-40-6, 12+5) cm Y-up -> (0.09, -0.17, 0.02) m.
    expect_near(m.at(0, m.role(Role::LeftToeTip)), Vec3(0.09, -0.17, 0.02), 1e-9);
    EXPECT_NEAR(m.fps, 30.0, 1e-12);  // 0.0333333 snapped to 1/30
}

TEST(BvhFk, UnitsAndUpAxisOptions) {
    LoadOptions o;
    o.units = LengthUnit::Mm;
    o.up_axis = UpAxis::Z;
    const Motion m = bvh_to_motion(parse_bvh(testing::humanoid_bvh(1), "h.bvh"), o);
    EXPECT_EQ(m.units_in, "mm");
    EXPECT_EQ(m.up_axis_in, "z");
    expect_near(m.at(0, m.role(Role::Head)), Vec3(0, 0.155, 0), 1e-12);
}

TEST(BvhFk, UnitInferenceFromStature) {
    EXPECT_EQ(infer_units_from_stature(1.75), "m");
    EXPECT_EQ(infer_units_from_stature(150.0), "cm");
    EXPECT_EQ(infer_units_from_stature(1800.0), "mm");
    EXPECT_EQ(infer_units_from_stature(68.0), "in");
    EXPECT_EQ(infer_units_from_stature(30.0), "cmu");  // CMU mocap conversions
    EXPECT_NEAR(metres_per_unit("cmu", "x") * 30.0, 1.69, 0.01);
}

TEST(BvhFk, BandaiBowNormalFrame0MatchesReadme) {
    IAT_REQUIRE_SHARED(path, "motions/bandai/dataset-1_bow_normal_001.bvh");
    const Motion m = load_motion(path.string());
    EXPECT_EQ(m.units_in, "cm");
    auto at = [&](const char* name, int frame) {
        const int i = m.find_point(name);
        EXPECT_GE(i, 0) << name;
        return i >= 0 ? m.at(frame, i) : Vec3(0.0);
    };
    // README §1.1 values in cm Y-up (x, y, z) -> (x, -z, y) / 100 m; printed to 0.1 cm.
    auto zup = [](double x, double y, double z) { return Vec3(x, -z, y) / 100.0; };
    expect_near(at("Hips", 0), zup(0.04, 94.0, 0.06), 0.0006);
    expect_near(at("Head", 0), zup(-0.3, 141.3, -3.7), 0.0006);
    expect_near(at("Head_end", 0), zup(-0.3, 151.3, -4.1), 0.0006);
    expect_near(at("Hand_L", 0), zup(23.3, 87.5, 4.9), 0.0006);
    expect_near(at("Hand_R", 0), zup(-21.6, 86.4, -2.9), 0.0006);
    expect_near(at("Toes_L_end", 0), zup(6.1, 2.4, 15.6), 0.0006);
    expect_near(at("Toes_R_end", 0), zup(-8.2, 2.8, 3.8), 0.0006);
    expect_near(at("Head", 70), zup(-1.2, 128.1, 23.5), 0.0006);
    EXPECT_EQ(m.find_point("joint_Root"), -1);  // dummy root is not a body point
}

}  // namespace
}  // namespace iamatree::motion
