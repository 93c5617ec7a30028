// The paper's equation (1) (scene/hermite.h), used by the sim's splines and the renderer.
#include "scene/hermite.h"

#include <gtest/gtest.h>

#include "core/math.h"

namespace iamatree::scene {
namespace {

TEST(Hermite, EndPointsMidpointAndTangents) {
    const Vec3 p0(0, 0, 1), m0(0, 0, 1), p1(0.6, 0, 1.3), m1(0, 0, -1);
    EXPECT_EQ(hermite_point(p0, m0, p1, m1, 0.0), p0);
    EXPECT_EQ(hermite_point(p0, m0, p1, m1, 1.0), p1);
    // t = 1/2: (p0 + p1)/2 + (m0 - m1)/8.
    const Vec3 mid = hermite_point(p0, m0, p1, m1, 0.5);
    const Vec3 expect = (p0 + p1) * 0.5 + (m0 - m1) * 0.125;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(mid[i], expect[i], 1e-15);
    EXPECT_EQ(hermite_tangent(p0, m0, p1, m1, 0.0), m0);
    EXPECT_EQ(hermite_tangent(p0, m0, p1, m1, 1.0), m1);
    // t = 1/2: 1.5 (p1 - p0) - (m0 + m1)/4.
    const Vec3 tm = hermite_tangent(p0, m0, p1, m1, 0.5);
    const Vec3 te = (p1 - p0) * 1.5 - (m0 + m1) * 0.25;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(tm[i], te[i], 1e-15);
}

TEST(Hermite, TangentIsTheDerivative) {
    const Vec3 p0(0.1, -0.2, 1), m0(0, 0, 1), p1(-0.4, 0.5, 1.2), m1(0, 0, -1.7);
    for (double t : {0.1, 0.37, 0.8}) {
        const double h = 1e-6;
        const Vec3 fd =
            (hermite_point(p0, m0, p1, m1, t + h) - hermite_point(p0, m0, p1, m1, t - h)) / (2 * h);
        const Vec3 an = hermite_tangent(p0, m0, p1, m1, t);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(fd[i], an[i], 1e-8);
    }
}

TEST(Hermite, FloatAndDoubleAgree) {
    const Vec3f a =
        hermite_point(Vec3f(0, 0, 1), Vec3f(0, 0, 1), Vec3f(1, 0, 1), Vec3f(0, 0, -1), 0.3f);
    const Vec3 b = hermite_point(Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 0, -1), 0.3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-6);
}

}  // namespace
}  // namespace iamatree::scene
