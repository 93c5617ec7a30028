#include "descriptors/finite_differences.h"

#include <gtest/gtest.h>

#include "descriptors/synthetic_motion.h"

namespace iamatree::descriptors {
namespace {

TEST(FiniteDifferences, CubicIsExactAndEndsCopyNearestValid) {
    // x(t) = (t³, 2t², t): v = (3t², 4t, 1), a = (6t, 4, 0), j = (6, 0, 0); central differences
    // are exact for the jerk of a cubic and for v up to the O(Δt²) term 1·Δt² of t³.
    const double fps = 100.0, dt = 1.0 / fps;
    auto m =
        test::point_motion([](double t, int) { return Vec3(t * t * t, 2 * t * t, t); }, 50, fps);
    Kinematics kin;
    central_differences({m.positions.data(), m.frame_count, 1}, dt, kin);
    for (int k = 1; k <= 48; ++k) {
        const double t = k * dt;
        EXPECT_NEAR(kin.vel(k, 0).x, 3 * t * t + dt * dt, 1e-9);
        EXPECT_NEAR(kin.vel(k, 0).y, 4 * t, 1e-9);
        EXPECT_NEAR(kin.acc(k, 0).x, 6 * t, 1e-7);
        EXPECT_NEAR(kin.acc(k, 0).y, 4.0, 1e-7);
    }
    for (int k = 2; k <= 47; ++k) EXPECT_NEAR(kin.jerk(k, 0).x, 6.0, 1e-4);
    EXPECT_EQ(kin.vel(0, 0), kin.vel(1, 0));
    EXPECT_EQ(kin.vel(49, 0), kin.vel(48, 0));
    EXPECT_EQ(kin.jerk(0, 0), kin.jerk(2, 0));
    EXPECT_EQ(kin.jerk(1, 0), kin.jerk(2, 0));
    EXPECT_EQ(kin.jerk(48, 0), kin.jerk(47, 0));
    EXPECT_EQ(kin.jerk(49, 0), kin.jerk(47, 0));
}

TEST(FiniteDifferences, NanPropagatesOnlyToItsStencil) {
    auto m = test::point_motion([](double t, int) { return Vec3(t, 0, 0); }, 20, 10.0);
    m.at(10, 0).x = std::nan("");
    Kinematics kin;
    central_differences({m.positions.data(), m.frame_count, 1}, 0.1, kin);
    EXPECT_TRUE(std::isnan(kin.vel(9, 0).x));
    EXPECT_TRUE(std::isnan(kin.vel(11, 0).x));
    EXPECT_FALSE(std::isnan(kin.vel(8, 0).x));
    EXPECT_FALSE(std::isnan(kin.vel(12, 0).x));
    EXPECT_TRUE(std::isnan(kin.jerk(8, 0).x));
    EXPECT_FALSE(std::isnan(kin.jerk(7, 0).x));
}

}  // namespace
}  // namespace iamatree::descriptors
