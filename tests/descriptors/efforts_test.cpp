// Each descriptor formula on analytic trajectories (issue 4 §5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "descriptors/bounding_volume.h"
#include "descriptors/com_offset.h"
#include "descriptors/extensiveness.h"
#include "descriptors/flow_effort.h"
#include "descriptors/shape_directional.h"
#include "descriptors/space_effort.h"
#include "descriptors/synthetic_motion.h"
#include "descriptors/time_effort.h"
#include "descriptors/weight_effort.h"

namespace iamatree::descriptors {
namespace {

constexpr double kFps = 200.0, kDt = 1.0 / kFps;

struct Fixture {
    motion::Motion m;
    SeriesView x;
    Kinematics kin;
    JointSet all;
    explicit Fixture(motion::Motion motion) : m(std::move(motion)) {
        x = {m.positions.data(), m.frame_count, m.point_count()};
        central_differences(x, 1.0 / m.fps, kin);
        std::vector<int> idx;
        for (int i = 0; i < m.point_count(); ++i) idx.push_back(i);
        all = uniform_joints(idx);
    }
};

// Circle of radius R at angular speed ω: speed v = Rω, curvature 1/R, tangential acceleration
// 0, so ‖a‖ = v²/R. Central differences: ‖a‖ = 2R(1 − cos ωΔt)/Δt² = v²/R·(1 − (ωΔt)²/12 + …).
constexpr double kR = 0.4, kOmega = 2.0 * kPi * 0.5;
Vec3 circle(double t, int) {
    return Vec3(kR * std::cos(kOmega * t), kR * std::sin(kOmega * t), 1.0);
}

TEST(TimeEffort, CircleAtConstantSpeedIsVSquaredOverR) {
    Fixture f(test::point_motion(circle, 400, kFps));
    std::vector<double> per, te, te1;
    WindowScratch ws;
    aggregated_acceleration(f.kin, f.all, per);
    time_effort(f.kin, per, 10, WindowAlign::Trailing, ws, te);
    time_effort(f.kin, per, 1, WindowAlign::Trailing, ws, te1);
    const double v = kR * kOmega, expected = v * v / kR;
    for (int k = 0; k < 400; ++k) {
        EXPECT_NEAR(te[k], expected, 1e-4 * expected) << k;
        EXPECT_NEAR(te1[k], expected, 1e-4 * expected) << k;
    }
}

TEST(ShapeDirectional, CircleHasCurvatureOneOverR) {
    Fixture f(test::point_motion(circle, 400, kFps, 2));
    std::vector<double> sd;
    ShapeScratch s;
    shape_directional(f.kin, f.all, 10, s, sd);
    for (int k = 0; k < 400; ++k) EXPECT_NEAR(sd[k], 1.0 / kR, 1e-3 / kR) << k;
}

TEST(ShapeDirectional, BlocksAreInterpolatedBetweenCentres) {
    // Frames between two block centres lie between the two block values.
    Fixture f(test::point_motion(circle, 100, kFps));
    std::vector<double> sd;
    ShapeScratch s;
    shape_directional(f.kin, f.all, 10, s, sd);
    ASSERT_EQ(s.block.size(), 10u);
    EXPECT_DOUBLE_EQ(s.centre[0], 4.5);
    EXPECT_DOUBLE_EQ(s.centre[9], 94.5);
    for (int k = 5; k < 95; ++k) {
        const int b = static_cast<int>((k - 4.5) / 10.0);
        const double lo = std::min(s.block[b], s.block[b + 1]),
                     hi = std::max(s.block[b], s.block[b + 1]);
        EXPECT_GE(sd[k], lo - 1e-12);
        EXPECT_LE(sd[k], hi + 1e-12);
    }
}

TEST(ShapeDirectional, StoppedHandReusesThePreviousBlock) {
    // Still for 0.5 s, circle until 1 s, then still again: the leading still blocks take the
    // first moving block's ratio and the trailing ones the last moving block's (no 0/0 blow-up).
    auto path = [](double t, int) { return circle(std::clamp(t, 0.5, 1.0), 0); };
    Fixture f(test::point_motion(path, 300, kFps));
    std::vector<double> sd;
    ShapeScratch s;
    shape_directional(f.kin, f.all, 10, s, sd);
    for (int b = 0; b < 10; ++b) EXPECT_DOUBLE_EQ(s.block[b], s.block[10]) << b;
    EXPECT_NEAR(s.block[12], 1.0 / kR, 1e-3 / kR);
    for (int b = 21; b < 30; ++b) EXPECT_DOUBLE_EQ(s.block[b], s.block[20]) << b;
    for (double v : sd) EXPECT_TRUE(std::isfinite(v));
}

TEST(SpaceEffort, StraightLineIsOne) {
    // Straight line with changing speed: path length = displacement, so S = 1.
    Fixture f(test::point_motion(
        [](double t, int i) { return Vec3(1, 2, 0.5) * (t * t + 0.3 * t) + Vec3(i, 0, 0); }, 300,
        kFps, 3));
    std::vector<double> s;
    SpaceScratch sc;
    space_effort(f.x, f.all, 10, WindowAlign::Trailing, sc, s);
    for (int k = 0; k < 300; ++k) EXPECT_NEAR(s[k], 1.0, 1e-9) << k;
}

TEST(SpaceEffort, CircleArcIsArcOverChord) {
    // Window of T = 10 frames spans 9 steps of angle ωΔt: L = 9·2R sin(ωΔt/2), D = 2R sin(9ωΔt/2).
    Fixture f(test::point_motion(circle, 300, kFps));
    std::vector<double> s;
    SpaceScratch sc;
    space_effort(f.x, f.all, 10, WindowAlign::Trailing, sc, s);
    const double h = kOmega * kDt;
    const double L = 9 * 2 * kR * std::sin(h / 2), D = 2 * kR * std::sin(9 * h / 2);
    EXPECT_NEAR(s[100], (L + kSpaceEpsilon_m) / (D + kSpaceEpsilon_m), 1e-9);
    EXPECT_DOUBLE_EQ(s[0], 1.0);  // window of one frame at the start
    // A static point gives exactly 1 thanks to ε.
    Fixture still(test::point_motion([](double, int) { return Vec3(0.1, 0.2, 0.3); }, 50, kFps));
    space_effort(still.x, still.all, 10, WindowAlign::Trailing, sc, s);
    EXPECT_DOUBLE_EQ(s[30], 1.0);
}

TEST(WeightEffort, KnownKineticEnergy) {
    // Two points at constant velocities (1,0,0) and (0,2,2) m/s: E = ½(1 + 8) = 4.5 m²/s².
    Fixture f(test::point_motion(
        [](double t, int i) { return i == 0 ? Vec3(t, 0, 0) : Vec3(0, 2 * t, 2 * t); }, 100, kFps,
        2));
    std::vector<double> per, wt;
    weight_effort(f.kin, f.all, 20, WindowAlign::Trailing, per, wt);
    for (int k = 0; k < 100; ++k) EXPECT_NEAR(wt[k], 4.5, 1e-9);
    // Mass weights 0.25 / 0.75: E = 0.25·1 + 0.75·8 = 6.25.
    JointSet w = f.all;
    reweight(w, {1.0, 3.0});
    weight_effort(f.kin, w, 20, WindowAlign::Trailing, per, wt);
    EXPECT_NEAR(wt[50], 6.25, 1e-9);
}

TEST(WeightEffort, IsTheMaximumOverTheWindow) {
    // x = t³/3: v = t² (+Δt²/3 from the central difference), E rises, so the trailing max is the
    // current frame's E and the centred max the last frame of the window.
    Fixture f(
        test::point_motion([](double t, int) { return Vec3(t * t * t / 3.0, 0, 0); }, 200, kFps));
    std::vector<double> per, tr, ce;
    weight_effort(f.kin, f.all, 20, WindowAlign::Trailing, per, tr);
    weight_effort(f.kin, f.all, 20, WindowAlign::Centred, per, ce);
    const auto v = [](int k) {
        const double t = k * kDt;
        return t * t + kDt * kDt / 3.0;
    };
    EXPECT_NEAR(tr[100], v(100) * v(100), 1e-9);
    EXPECT_NEAR(ce[100], v(109) * v(109), 1e-9);
}

TEST(FlowEffort, CubicHasConstantJerk) {
    // x = (t³, 0, 0): ‖j‖ = 6; y = (0, 2t³, 0) on a second point: 12; mean 9 m/s³.
    Fixture f(test::point_motion(
        [](double t, int i) { return Vec3(i == 0 ? t * t * t : 0, i == 1 ? 2 * t * t * t : 0, 0); },
        100, kFps, 2));
    std::vector<double> per, fl;
    WindowScratch ws;
    flow_effort(f.kin, f.all, 20, WindowAlign::Trailing, per, ws, fl);
    for (int k = 0; k < 100; ++k) EXPECT_NEAR(fl[k], 9.0, 1e-3) << k;
}

TEST(BoundingVolume, BoxOfThePoints) {
    auto m = test::point_motion(
        [](double t, int i) {
            return Vec3(i == 1 ? 2.0 : 0.0, i == 2 ? 3.0 + t : 0.0, i == 3 ? 0.5 : 0.0);
        },
        10, kFps, 4);
    std::vector<double> bv;
    std::vector<int> idx{0, 1, 2, 3};
    bounding_volume({m.positions.data(), 10, 4}, uniform_joints(idx), bv);
    EXPECT_NEAR(bv[0], 2.0 * 3.0 * 0.5, 1e-12);
    EXPECT_NEAR(bv[9], 2.0 * (3.0 + 9 * kDt) * 0.5, 1e-12);
}

TEST(Extensiveness, MeanDistanceToTheCom) {
    auto m = test::point_motion([](double, int i) { return Vec3(i + 1.0, 0, 0); }, 3, kFps, 3);
    std::vector<Vec3> com(3, Vec3(0.0));
    std::vector<double> ext;
    extensiveness({m.positions.data(), 3, 3}, com, {0, 1, 2}, ext);
    EXPECT_NEAR(ext[1], 2.0, 1e-12);
}

TEST(ComOffset, HeadingIsRemoved) {
    // Hips line along +X (yaw 0) and along +Y (yaw 90°): the same body-frame offset (0.1, -0.2,
    // 0.3).
    for (double yaw : {0.0, kPi / 2, 2.5}) {
        const double c = std::cos(yaw), s = std::sin(yaw);
        auto rot = [&](Vec3 v) { return Vec3(c * v.x - s * v.y, s * v.x + c * v.y, v.z); };
        auto m = test::point_motion(
            [&](double, int i) {
                if (i == 0) return Vec3(1, 2, 0.9);
                return Vec3(1, 2, 0.9) + rot(Vec3(i == 1 ? 0.1 : -0.1, 0, 0));
            },
            2, kFps, 3);
        std::vector<Vec3> com(2, Vec3(1, 2, 0.9) + rot(Vec3(0.1, -0.2, 0.3))), d;
        com_offset({m.positions.data(), 2, 3}, com, 0, 1, 2, d);
        EXPECT_NEAR(d[0].x, 0.1, 1e-12);
        EXPECT_NEAR(d[0].y, -0.2, 1e-12);
        EXPECT_NEAR(d[0].z, 0.3, 1e-12);
    }
}

}  // namespace
}  // namespace iamatree::descriptors
