// Munsell -> LCHab / XYZ / linear Rec.709 against munsell.js 1.1.6.
#include "color/munsell_convert.h"

#include <gtest/gtest.h>

#include <cmath>

#include "color/cie.h"
#include "color/color_test_util.h"
#include "color/munsell_spec.h"
#include "color/value_y.h"
#include "support/test_support.h"

namespace iamatree::color {
namespace {

using test_util::read_csv;

// The 60 shared vectors (munsell,hue100,value,chroma,lin_r,lin_g,lin_b,srgb8_r,srgb8_g,srgb8_b):
// linear within 1e-4, sRGB8 within +-1 when in gamut.
TEST(MunsellConvert, SharedVectors) {
    IAT_REQUIRE_SHARED(path, "color/munsell_vectors.csv");
    const auto rows = read_csv(path.string());
    ASSERT_EQ(rows.size(), 60u);
    for (const auto& r : rows) {
        ASSERT_EQ(r.size(), 10u);
        const MunsellColor m = parse_munsell(r[0]);
        EXPECT_NEAR(m.hue100, std::stod(r[1]), 1e-9) << r[0];
        EXPECT_DOUBLE_EQ(m.value, std::stod(r[2])) << r[0];
        EXPECT_DOUBLE_EQ(m.chroma, std::stod(r[3])) << r[0];
        const Vec3 lin = munsell_to_linear_srgb(m.hue100, m.value, m.chroma);
        const Vec3 want{std::stod(r[4]), std::stod(r[5]), std::stod(r[6])};
        EXPECT_NEAR(lin.x, want.x, 1e-4) << r[0];
        EXPECT_NEAR(lin.y, want.y, 1e-4) << r[0];
        EXPECT_NEAR(lin.z, want.z, 1e-4) << r[0];
        const bool in_gamut =
            want.x >= 0 && want.y >= 0 && want.z >= 0 && want.x <= 1 && want.y <= 1 && want.z <= 1;
        if (in_gamut) {
            const auto s8 = linear_to_srgb8(lin);
            for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(s8[k] - std::stoi(r[7 + k])), 1) << r[0];
        }
    }
}

// Our own sweep by munsell.js (tools/munsell/reference.js): every hue including the 0/100
// wrap, dark values < 1, values to 10, chroma to 60 (extrapolated beyond 50).
TEST(MunsellConvert, MunsellJsSweep) {
    const auto rows = read_csv(std::string(IAT_COLOR_TEST_DIR) + "/munsell_js_reference.csv");
    ASSERT_GT(rows.size(), 2000u);
    double worst_lin = 0, worst_lch = 0;
    for (const auto& r : rows) {
        ASSERT_EQ(r.size(), 15u);
        const double h = std::stod(r[0]), v = std::stod(r[1]), c = std::stod(r[2]);
        const Vec3 lch = munsell_to_lchab(h, v, c);
        const Vec3 xyz = munsell_to_xyz_d65(h, v, c);
        const Vec3 lin = munsell_to_linear_srgb(h, v, c);
        const std::string what = r[0] + " " + r[1] + "/" + r[2];
        EXPECT_NEAR(lch.x, std::stod(r[3]), 1e-8) << what;
        EXPECT_NEAR(lch.y, std::stod(r[4]), 1e-8) << what;
        if (std::stod(r[4]) > 1e-6) {  // hue angle of a neutral is arbitrary
            const double dh = std::remainder(lch.z - std::stod(r[5]), 360.0);
            EXPECT_NEAR(dh, 0.0, 1e-7) << what;
        }
        worst_lch = std::max(worst_lch, std::abs(lch.x - std::stod(r[3])));
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(xyz[k], std::stod(r[6 + k]), 1e-9) << what;
            // Linear differs only by the neutral-white correction of the sRGB matrix (cie.h).
            EXPECT_NEAR(lin[k], std::stod(r[9 + k]), 8.2e-5) << what;
            worst_lin = std::max(worst_lin, std::abs(lin[k] - std::stod(r[9 + k])));
        }
        const auto s8 = linear_to_srgb8(lin);
        for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(s8[k] - std::stoi(r[12 + k])), 1) << what;
    }
    RecordProperty("worst_linear_error", std::to_string(worst_lin));
}

TEST(MunsellConvert, GreyAxisIsNeutral) {
    for (int i = 0; i <= 100; ++i) {
        const double v = i * 0.1;
        const Vec3 lab = munsell_to_lab(0.0, v, 0.0);
        EXPECT_NEAR(lab.y, 0.0, 1e-12);
        EXPECT_NEAR(lab.z, 0.0, 1e-12);
        const Vec3 rgb = munsell_to_linear_srgb(37.5, v, 0.0);  // hue is irrelevant at chroma 0
        EXPECT_NEAR(rgb.x, rgb.y, 1e-6) << v;
        EXPECT_NEAR(rgb.y, rgb.z, 1e-6) << v;
    }
}

TEST(MunsellConvert, LuminanceMonotoneInValue) {
    for (double h : {0.0, 25.0, 50.0, 75.0}) {
        for (double c : {0.0, 4.0, 10.0}) {
            double last = -1.0;
            for (int i = 0; i <= 200; ++i) {
                const double y = munsell_to_xyz_c(h, i * 0.05, c).y;
                EXPECT_GT(y, last) << h << " " << i * 0.05 << "/" << c;
                last = y;
            }
        }
    }
}

TEST(MunsellConvert, HueWrapsAt100) {
    // 10RP (hue100 100) and 0R (0) are the same colour; so are -2.5 and 97.5.
    const Vec3 a = munsell_to_linear_srgb(100.0, 5.0, 8.0),
               b = munsell_to_linear_srgb(0.0, 5.0, 8.0);
    EXPECT_EQ(a, b);
    const Vec3 c = munsell_to_linear_srgb(-2.5, 5.0, 8.0),
               d = munsell_to_linear_srgb(97.5, 5.0, 8.0);
    EXPECT_NEAR(glm::length(c - d), 0.0, 1e-12);
    const MunsellColor rp = parse_munsell("10RP 5/8"), r0 = parse_munsell("0R 5/8");
    EXPECT_EQ(munsell_to_linear_srgb(rp.hue100, rp.value, rp.chroma),
              munsell_to_linear_srgb(r0.hue100, r0.value, r0.chroma));
}

TEST(MunsellConvert, ContinuousAcrossHueAndChroma) {
    // No jumps when crossing grid lines: a small step changes Lab by a small amount.
    for (double h = 0.0; h < 100.0; h += 0.37) {
        const Vec3 a = munsell_to_lab(h, 5.5, 7.9), b = munsell_to_lab(h + 1e-6, 5.5, 7.9 + 1e-6);
        EXPECT_LT(glm::length(a - b), 1e-3) << h;
    }
}

TEST(MunsellConvert, GridLstarMatchesAstmValue) {
    // The table's L* of integer values agrees with the ASTM D1535 L* (to the table's 5 decimals).
    for (int v = 1; v <= 9; ++v)
        EXPECT_NEAR(munsell_to_lchab(0, v, 0).x, munsell_value_to_lstar(v), 2e-5);
}

}  // namespace
}  // namespace iamatree::color
