// Gamut mapping keeps hue angle and value, lands on the boundary, never clips channels.
#include "color/gamut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "color/cie.h"
#include "color/munsell_convert.h"

namespace iamatree::color {
namespace {

// Lab of a linear Rec.709 colour, via XYZ D65 -> C (inverse Bradford).
Vec3 lab_of_linear(const Vec3& rgb) {
    const Matrix3& m = bradford_c_to_d65();
    // Solve m x = xyz_d65 by Cramer (test-only helper).
    const Vec3 y = linear_srgb_to_xyz(rgb);
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    auto col = [&](int c) {
        Matrix3 k = m;
        for (int r = 0; r < 3; ++r) k[r][c] = y[r];
        return (k[0][0] * (k[1][1] * k[2][2] - k[1][2] * k[2][1]) -
                k[0][1] * (k[1][0] * k[2][2] - k[1][2] * k[2][0]) +
                k[0][2] * (k[1][0] * k[2][1] - k[1][1] * k[2][0])) /
               det;
    };
    return xyz_to_lab({col(0), col(1), col(2)}, kWhiteC);
}

TEST(Gamut, InGamutColoursAreUnchanged) {
    const GamutMapped g = map_to_gamut(35.0, 6.0, 4.0);
    EXPECT_TRUE(g.in_gamut);
    EXPECT_EQ(g.chroma, 4.0);
    const Vec3 rgb = munsell_to_linear_srgb(35.0, 6.0, 4.0);
    EXPECT_NEAR(glm::length(g.linear - rgb), 0.0, 1e-15);
}

TEST(Gamut, OutOfGamutKeepsHueAndValueAndLandsOnBoundary) {
    int mapped = 0;
    for (double h = 0.0; h < 100.0; h += 2.5) {
        for (double v : {0.5, 2.0, 4.5, 7.0, 9.0}) {
            const double chroma = 24.0;
            const Vec3 raw = munsell_to_linear_srgb(h, v, chroma);
            const GamutMapped g = map_to_gamut(h, v, chroma);
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(g.linear[k], 0.0);
                EXPECT_LE(g.linear[k], 1.0);
            }
            if (in_unit_cube(raw)) continue;
            ++mapped;
            EXPECT_FALSE(g.in_gamut);
            EXPECT_LT(g.chroma, chroma);
            // On the boundary: some channel at 0 or 1.
            const double lo = std::min({g.linear.x, g.linear.y, g.linear.z});
            const double hi = std::max({g.linear.x, g.linear.y, g.linear.z});
            EXPECT_TRUE(lo < 1e-6 || hi > 1.0 - 1e-6) << h << " " << v;
            // Same value (L*) and hue angle as the Munsell colour at the reduced chroma, and the
            // same hue angle as the requested colour's LCHab within the interpolation's hue drift.
            const Vec3 want = munsell_to_lchab(h, v, g.chroma);
            const Vec3 got = lab_to_lchab(lab_of_linear(g.linear));
            EXPECT_NEAR(got.x, want.x, 1e-6) << h << " " << v;
            if (want.y > 1e-3) EXPECT_NEAR(std::remainder(got.z - want.z, 360.0), 0.0, 1e-5);
        }
    }
    EXPECT_GT(mapped, 100);
}

TEST(Gamut, WhiteIsInGamut) {
    // N 10 maps to an exact grey just below 1 (munsell.js's has G = 1.00004, out of gamut).
    const GamutMapped g = map_to_gamut(0.0, 10.0, 0.0);
    EXPECT_TRUE(g.in_gamut);
    EXPECT_EQ(g.linear.x, g.linear.y);
    EXPECT_NEAR(g.linear.x, 0.99996, 1e-5);
}

}  // namespace
}  // namespace iamatree::color
