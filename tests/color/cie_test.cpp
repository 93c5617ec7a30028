// CIE conversions: the derived matrices equal munsell.js's constants; round trips.
#include "color/cie.h"

#include <gtest/gtest.h>

namespace iamatree::color {
namespace {

void expect_matrix_near(const Matrix3& a, const Matrix3& b, double tol) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(a[i][j], b[i][j], tol) << i << "," << j;
}

TEST(Cie, BradfordMatchesMunsellJs) {
    // ILLUMINANT_D65.catMatrixCToThis of munsell.js 1.1.6 (from dufy).
    const Matrix3 ref{{{0.9904112147597705, -0.00718628493839008, -0.011587161829988951},
                       {-0.012395677058354078, 1.01560663662526, -0.0029181533414322086},
                       {-0.003558889496942143, 0.006762494889396557, 0.9182865019746504}}};
    expect_matrix_near(bradford_c_to_d65(), ref, 1e-14);
    const Vec3 w = xyz_c_to_d65(kWhiteC);  // white maps to white
    EXPECT_NEAR(w.x, kWhiteD65.x, 1e-14);
    EXPECT_NEAR(w.y, kWhiteD65.y, 1e-14);
    EXPECT_NEAR(w.z, kWhiteD65.z, 1e-14);
}

TEST(Cie, SrgbMatrixIsMunsellJsWithNeutralWhite) {
    // munsell.js's XYZ -> sRGB; ours differs only in the Y column, by less than 8e-5, so that the
    // D65 white maps to an exact grey.
    const Matrix3 dufy{{{3.240646461582504, -1.537229731776316, -0.49856099408961585},
                        {-0.969260718909152, 1.876000564872059, 0.04155578980259398},
                        {0.05563672378977863, -0.2040013205625215, 1.0570977520057931}}};
    const Matrix3& m = xyz_d65_to_linear_srgb();
    for (int r = 0; r < 3; ++r) {
        EXPECT_EQ(m[r][0], dufy[r][0]);
        EXPECT_EQ(m[r][2], dufy[r][2]);
        EXPECT_NEAR(m[r][1], dufy[r][1], 8e-5);
    }
    const Vec3 white = xyz_to_linear_srgb(kWhiteD65);
    EXPECT_NEAR(white.x, white.y, 1e-15);
    EXPECT_NEAR(white.y, white.z, 1e-15);
    EXPECT_NEAR(white.x, 0.99996, 1e-5);
    const Vec3 rgb{0.2, 0.5, 0.9};
    EXPECT_NEAR(glm::length(xyz_to_linear_srgb(linear_srgb_to_xyz(rgb)) - rgb), 0.0, 1e-14);
}

TEST(Cie, LabRoundTrip) {
    for (const Vec3 lab :
         {Vec3{50, 20, -30}, Vec3{5, 1, 2}, Vec3{95, -10, 80}, Vec3{0.5, 0.1, -0.1}}) {
        const Vec3 back = xyz_to_lab(lab_to_xyz(lab, kWhiteC), kWhiteC);
        EXPECT_NEAR(glm::length(back - lab), 0.0, 1e-10);
        const Vec3 lch = lab_to_lchab(lab);
        EXPECT_NEAR(glm::length(lchab_to_lab(lch) - lab), 0.0, 1e-12);
        EXPECT_GE(lch.z, 0.0);
        EXPECT_LT(lch.z, 360.0);
    }
}

TEST(Cie, SrgbTransfer) {
    EXPECT_DOUBLE_EQ(srgb_encode(0.0), 0.0);
    EXPECT_NEAR(srgb_encode(1.0), 1.0, 1e-15);
    EXPECT_NEAR(srgb_encode(0.18), 0.4613561295, 1e-9);
    for (double x = -0.5; x <= 1.5; x += 0.01) EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-12);
    const auto s = linear_to_srgb8({1.2, 0.5, -0.1});
    EXPECT_EQ(s[0], 255);
    EXPECT_EQ(s[1], 188);
    EXPECT_EQ(s[2], 0);
}

}  // namespace
}  // namespace iamatree::color
