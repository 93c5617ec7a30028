#include "motion/c3d_motion.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "motion/c3d_test_writer.h"
#include "motion/marker_set.h"
#include "support/test_support.h"

namespace iamatree::motion {
namespace {

using test::C3dSpec;
using test::write_c3d;

C3dSpec plug_in_gait_spec() {
    C3dSpec s;
    s.labels = {"S:LFHD", "S:RFHD", "S:LBHD", "S:RBHD", "S:C7",   "S:CLAV", "S:LSHO",
                "S:RSHO", "S:LELB", "S:RELB", "S:LWRA", "S:LWRB", "S:RWRA", "S:RWRB",
                "S:LFIN", "S:RFIN", "S:LASI", "S:RASI", "S:LPSI", "S:RPSI", "S:LKNE",
                "S:RKNE", "S:LANK", "S:RANK", "S:LTOE", "S:RTOE"};
    s.scale = 0.5;
    s.frames = 30;
    return s;
}

TEST(C3dMotion, UnitsToMetresAndUpAxis) {
    C3dSpec s;
    s.units = "cm";
    const C3dFile f = parse_c3d(write_c3d(s), "u.c3d");
    LoadOptions o;
    o.markerset = "none";
    Motion m = c3d_to_motion(f, o);
    EXPECT_EQ(m.format, "c3d");
    EXPECT_EQ(m.units_in, "cm");
    EXPECT_EQ(m.up_axis_in, "z");
    EXPECT_EQ(m.frame_count, 20);
    EXPECT_EQ(m.point_count(), 3);
    const auto v = s.value(4, 2);
    EXPECT_NEAR(m.at(4, 2).x, v[0] * 0.01, 1e-3);
    EXPECT_NEAR(m.at(4, 2).z, v[2] * 0.01, 1e-3);

    o.up_axis = UpAxis::Y;
    m = c3d_to_motion(f, o);
    EXPECT_EQ(m.up_axis_in, "y");
    EXPECT_NEAR(m.at(4, 2).x, v[0] * 0.01, 1e-3);  // (x, y, z) -> (x, -z, y)
    EXPECT_NEAR(m.at(4, 2).y, -v[2] * 0.01, 1e-3);
    EXPECT_NEAR(m.at(4, 2).z, v[1] * 0.01, 1e-3);

    EXPECT_FALSE(enum_from_name<UpAxis>("w"));
    o.units = LengthUnit::Cmu;  // a BVH-only unit
    EXPECT_THROW(c3d_to_motion(f, o), Error);
    o.up_axis.reset();
    o.units = LengthUnit::M;
    m = c3d_to_motion(f, o);
    EXPECT_NEAR(m.at(4, 2).x, v[0], 0.06);
}

TEST(C3dMotion, MarkerSetGivesRolePointsAndFillsShortGaps) {
    C3dSpec s = plug_in_gait_spec();
    // LELB (index 8) missing for 3 frames (filled at 100 Hz, 0.1 s = 10 frames);
    // LWRA and LWRB (10, 11) both missing for 15 frames (too long): left_hand is NaN there.
    s.invalid = [](int f, int p) {
        return (p == 8 && f >= 5 && f < 8) || ((p == 10 || p == 11) && f >= 10 && f < 25);
    };
    const C3dFile f = parse_c3d(write_c3d(s), "pig.c3d");
    C3dLoadReport rep;
    const Motion m = c3d_to_motion(f, LoadOptions{}, &rep);
    EXPECT_EQ(rep.markerset, "plug-in-gait");
    EXPECT_TRUE(rep.markerset_complete);
    EXPECT_EQ(rep.max_gap_frames, 10);
    EXPECT_EQ(rep.filled_samples, 3);
    for (Role r : required_roles()) EXPECT_TRUE(m.has(r)) << role_name(r);
    EXPECT_EQ(m.role(Role::Root), m.role(Role::Pelvis));
    EXPECT_EQ(m.point_names[m.role(Role::LeftHand)], "left_hand");
    EXPECT_EQ(m.point_count(), 26 + static_cast<int>(rep.roles.size()));

    // left_knee = LKNE (index 20); pelvis = centroid of 16..19.
    EXPECT_EQ(m.at(3, m.role(Role::LeftKnee)), m.at(3, 20));
    const Vec3 pelvis = (m.at(3, 16) + m.at(3, 17) + m.at(3, 18) + m.at(3, 19)) / 4.0;
    EXPECT_NEAR(glm::length(m.at(3, m.role(Role::Pelvis)) - pelvis), 0.0, 1e-12);
    EXPECT_FALSE(std::isnan(m.at(6, 8).x));                       // filled
    EXPECT_TRUE(std::isnan(m.at(12, m.role(Role::LeftHand)).x));  // all markers missing
    EXPECT_FALSE(std::isnan(m.at(12, m.role(Role::RightHand)).x));

    // Reported gaps: LWRA, LWRB and left_hand, 15 frames each.
    ASSERT_EQ(rep.gaps.size(), 3u);
    for (const auto& g : rep.gaps) EXPECT_EQ(g.longest_frames, 15);
}

TEST(C3dMotion, ForcedMarkerSets) {
    const C3dFile f = parse_c3d(write_c3d(plug_in_gait_spec()), "pig.c3d");
    LoadOptions o;
    o.markerset = "Helen-Hayes";  // names are case-insensitive; lower body only
    C3dLoadReport rep;
    Motion m = c3d_to_motion(f, o, &rep);
    EXPECT_EQ(rep.markerset, "helen-hayes");
    EXPECT_FALSE(rep.markerset_complete);
    EXPECT_TRUE(m.has(Role::LeftKnee));
    EXPECT_FALSE(m.has(Role::Head));

    o.markerset = "qualisys-pyomeca";  // none of its labels are here
    try {
        c3d_to_motion(f, o);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("missing roles: pelvis"), std::string::npos)
            << e.what();
    }
    o.markerset = "no-such-set";
    EXPECT_THROW(c3d_to_motion(f, o), Error);

    const auto dir = test::temp_dir();
    const auto file = (dir / "knees.toml").string();
    std::ofstream(file)
        << "name = \"knees\"\n[roles]\nleft_knee = [\"*:LKNE\"]\nright_knee = [\"RKNE\"]\n";
    o.markerset = file;
    m = c3d_to_motion(f, o, &rep);
    EXPECT_EQ(rep.markerset, "knees");
    EXPECT_TRUE(m.has(Role::RightKnee));
}

}  // namespace
}  // namespace iamatree::motion
