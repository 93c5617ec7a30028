// Resampling: frame-time snapping, natural cubic spline properties, NaN gaps.
#include "motion/resample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace iamatree::motion {
namespace {

Motion one_point(const std::vector<double>& xs, double fps) {
    Motion m;
    m.point_names = {"p"};
    m.fps = fps;
    m.frame_count = static_cast<int>(xs.size());
    for (double x : xs) m.positions.push_back(Vec3(x, 2.0 * x, -x));
    return m;
}

TEST(Resample, SnapFrameTime) {
    EXPECT_EQ(snap_frame_time(0.0333333), 1.0 / 30.0);
    EXPECT_EQ(snap_frame_time(0.00833333), 1.0 / 120.0);
    EXPECT_EQ(snap_frame_time(0.005), 1.0 / 200.0);
    EXPECT_EQ(snap_frame_time(0.034), 0.034);  // 2 % off 1/29: not snapped
    EXPECT_EQ(snap_frame_time(2.5), 2.5);
}

TEST(Resample, LinearDataIsReproducedAndEndpointsKept) {
    std::vector<double> xs;
    for (int i = 0; i < 31; ++i) xs.push_back(0.1 * i);
    const Motion r = resample(one_point(xs, 1.0 / 0.0333333), 200.0);
    EXPECT_EQ(r.frame_count, 201);  // 1 s at 200 Hz, both ends included
    EXPECT_EQ(r.fps, 200.0);
    for (int j = 0; j < r.frame_count; ++j) {
        const double x = 3.0 * j / 200.0;  // 0.1 per 1/30 s
        EXPECT_NEAR(r.at(j, 0).x, x, 1e-12);
        EXPECT_NEAR(r.at(j, 0).y, 2 * x, 1e-12);
    }
}

TEST(Resample, NaturalSplineInterpolatesAndIsSmooth) {
    std::vector<double> xs;
    for (int i = 0; i < 40; ++i) xs.push_back(std::sin(0.3 * i));
    const Motion m = one_point(xs, 30.0);
    const Motion r = resample(m, 210.0);  // 7 output samples per input frame
    for (int i = 0; i < 40; ++i) EXPECT_NEAR(r.at(7 * i, 0).x, xs[i], 1e-12);
    // Close to the underlying sine between knots (away from the natural ends).
    for (int j = 35; j < 7 * 35; ++j) EXPECT_NEAR(r.at(j, 0).x, std::sin(0.3 * j / 7.0), 2e-3);
    // C2: second differences continuous across a knot.
    const double h = 1.0 / 210.0;
    auto acc = [&](int j) {
        return (r.at(j + 1, 0).x - 2 * r.at(j, 0).x + r.at(j - 1, 0).x) / (h * h);
    };
    EXPECT_NEAR(acc(70), 0.5 * (acc(69) + acc(71)), 0.05 * std::abs(acc(70)) + 1e-3);
}

TEST(Resample, NaNGapsStayNaN) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Motion m = one_point({0, 1, 2, nan, nan, 5, 6, 7, 8}, 10.0);
    const Motion r = resample(m, 20.0);
    EXPECT_EQ(r.frame_count, 17);
    EXPECT_NEAR(r.at(4, 0).x, 2.0, 1e-12);
    EXPECT_TRUE(std::isnan(r.at(5, 0).x));
    EXPECT_TRUE(std::isnan(r.at(9, 0).x));
    EXPECT_NEAR(r.at(10, 0).x, 5.0, 1e-12);
    EXPECT_NEAR(r.at(11, 0).x, 5.5, 1e-12);
}

TEST(Resample, RejectsBadRates) {
    EXPECT_THROW(resample(one_point({0, 1}, 30.0), 0.0), Error);
    EXPECT_THROW(resample(one_point({0, 1}, 0.0), 200.0), Error);
}

}  // namespace
}  // namespace iamatree::motion
