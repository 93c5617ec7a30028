// The real C3D files of ../shared/motions/c3d against their MANIFEST check values.
#include <gtest/gtest.h>

#include "motion/c3d_motion.h"
#include "motion/marker_set.h"
#include "support/test_support.h"

namespace iamatree::motion {
namespace {

void expect_xyz(const C3dFile& f, int frame, int point, double x, double y, double z, double tol) {
    const float* q = &f.xyz[3 * (static_cast<std::size_t>(frame) * f.point_count + point)];
    EXPECT_NEAR(q[0], x, tol) << f.name << " frame " << frame << " point " << point;
    EXPECT_NEAR(q[1], y, tol) << f.name;
    EXPECT_NEAR(q[2], z, tol) << f.name;
}

TEST(C3dShared, Eb015VariantsMatchTheManifestAndEachOther) {
    IAT_REQUIRE_SHARED(pi, "motions/c3d/Eb015pi.c3d");
    const C3dFile a = read_c3d(pi.string());
    const C3dFile b = read_c3d((pi.parent_path() / "Eb015vr.c3d").string());
    const C3dFile c = read_c3d((pi.parent_path() / "Eb015si.c3d").string());
    EXPECT_EQ(a.processor, C3dProcessor::Intel);
    EXPECT_EQ(b.processor, C3dProcessor::Dec);
    EXPECT_EQ(c.processor, C3dProcessor::Mips);
    EXPECT_FALSE(a.float_storage);
    EXPECT_TRUE(b.float_storage);
    EXPECT_FALSE(c.float_storage);
    for (const C3dFile* f : {&a, &b, &c}) {
        EXPECT_EQ(f->point_count, 26);
        EXPECT_EQ(f->frame_count, 450);
        EXPECT_EQ(f->first_frame, 1);
        EXPECT_DOUBLE_EQ(f->rate_hz, 50.0);
        EXPECT_EQ(f->units, "mm");
        EXPECT_EQ(f->labels.front(), "RFT1");
        EXPECT_EQ(f->labels.back(), "pv4");
        EXPECT_EQ(f->analog_channels, 16);
        EXPECT_DOUBLE_EQ(f->analog_rate_hz, 200.0);
        EXPECT_EQ(f->analog_samples_per_frame, 4);
        EXPECT_EQ(f->x_screen, "+Y");
        EXPECT_EQ(f->y_screen, "+Z");
        expect_xyz(*f, 0, 0, 248.5833, 226.8333, 37.4167, 1e-3);
        expect_xyz(*f, 0, 1, 212.6667, 218.3333, 88.9167, 1e-3);
        expect_xyz(*f, 449, 0, 324.5833, 2248.0, 33.75, 1e-3);
        EXPECT_EQ(f->fourth[0], 15888.0f);
        EXPECT_EQ(f->fourth[449 * 26], 9742.0f);
    }
    // Same coordinates everywhere within quantisation (|scale| = 0.0833 mm).
    ASSERT_EQ(a.xyz.size(), b.xyz.size());
    ASSERT_EQ(a.xyz.size(), c.xyz.size());
    int valid = 0;
    for (std::size_t i = 0; i < a.xyz.size(); ++i) {
        EXPECT_EQ(std::isnan(a.xyz[i]), std::isnan(b.xyz[i])) << i;
        EXPECT_EQ(std::isnan(a.xyz[i]), std::isnan(c.xyz[i])) << i;
        if (std::isnan(a.xyz[i])) continue;
        ++valid;
        ASSERT_NEAR(a.xyz[i], b.xyz[i], 0.0834) << i;
        ASSERT_EQ(a.xyz[i], c.xyz[i]) << i;
    }
    EXPECT_GT(valid, 26 * 450 * 3 / 2);
}

TEST(C3dShared, QualisysMatchesTheManifest) {
    IAT_REQUIRE_SHARED(path, "motions/c3d/Qualisys.c3d");
    const C3dFile f = read_c3d(path.string());
    EXPECT_EQ(f.processor, C3dProcessor::Intel);
    EXPECT_TRUE(f.float_storage);
    EXPECT_EQ(f.point_count, 55);
    EXPECT_DOUBLE_EQ(f.rate_hz, 200.0);
    EXPECT_EQ(f.first_frame, 705);
    EXPECT_EQ(f.frame_count, 340);
    EXPECT_EQ(f.analog_channels, 69);
    EXPECT_DOUBLE_EQ(f.analog_rate_hz, 2000.0);
    EXPECT_EQ(f.analog_samples_per_frame, 10);
    EXPECT_EQ(f.trailing_bytes, 416);
    EXPECT_EQ(f.labels.front(), "L_IAS");
    EXPECT_EQ(f.labels.back(), "R_SAJ");
    EXPECT_EQ(f.x_screen, "-X");
    EXPECT_EQ(f.y_screen, "-Z");
    expect_xyz(f, 0, 0, -220.1226, 306.4248, 846.3361, 1e-3);
    expect_xyz(f, 0, 1, -398.1731, 237.0688, 872.8574, 1e-3);
    expect_xyz(f, 339, 0, 2266.2837, 315.5139, 856.4126, 1e-3);
    EXPECT_EQ(f.fourth[0], 19.0f);
    EXPECT_EQ(f.fourth[339 * 55], 11.0f);
}

TEST(C3dShared, QualisysGetsEveryRoleFromItsMarkerSet) {
    IAT_REQUIRE_SHARED(path, "motions/c3d/Qualisys.c3d");
    C3dLoadReport rep;
    const Motion m = c3d_to_motion(read_c3d(path.string()), LoadOptions{}, &rep);
    EXPECT_EQ(rep.markerset, "qualisys-pyomeca");
    EXPECT_TRUE(rep.markerset_complete);
    for (Role r : required_roles()) EXPECT_TRUE(m.has(r)) << role_name(r);
    EXPECT_TRUE(m.has(Role::HeadTop));
    EXPECT_TRUE(m.has(Role::LeftHandTip));
    EXPECT_NEAR(m.at(0, 0).x, -0.2201226, 1e-6);  // metres, as stored (Z up)
    EXPECT_GT(m.stature_m, 1.4);
    EXPECT_LT(m.stature_m, 2.1);
    // Z up: the head is above the pelvis, the pelvis above the ankles.
    const Vec3 head = m.at(100, m.role(Role::Head));
    const Vec3 pelvis = m.at(100, m.role(Role::Pelvis));
    const Vec3 ankle = m.at(100, m.role(Role::LeftAnkle));
    EXPECT_GT(head.z, pelvis.z + 0.3);
    EXPECT_GT(pelvis.z, ankle.z + 0.5);
}

}  // namespace
}  // namespace iamatree::motion
