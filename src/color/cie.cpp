#include "color/cie.h"

#include <algorithm>
#include <cmath>

namespace iamatree::color {
namespace {

constexpr double kDelta = 6.0 / 29.0;
constexpr double kEpsilon = 216.0 / 24389.0;              // (6/29)^3
constexpr double kKappaOver116 = 24389.0 / 27.0 / 116.0;  // (29/6)^2 / 3
constexpr double kOffset = 16.0 / 116.0;
constexpr double kDegPerRad = 360.0 / (2.0 * kPi);

// f^-1 of CIE f: t^3 above 6/29, else 3 (6/29)^2 (t - 4/29).
double cie_f_inverse(double t) {
    return t > kDelta ? t * t * t : (t - kOffset) * (3.0 * kDelta * kDelta);
}

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
    Matrix3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    return r;
}

Matrix3 inverse(const Matrix3& m) {
    // Adjugate / determinant (well conditioned for these colour matrices).
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    Matrix3 r{};
    r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
    r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
    r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
    r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
    r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
    r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
    r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
    r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
    r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
    return r;
}

Matrix3 make_bradford_c_to_d65() {
    // Bradford cone-response matrix (Lam 1985).
    const Matrix3 b{
        {{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};
    const Vec3 src = mul(b, kWhiteC), dst = mul(b, kWhiteD65);
    const Matrix3 scale{{{dst.x / src.x, 0, 0}, {0, dst.y / src.y, 0}, {0, 0, dst.z / src.z}}};
    return multiply(inverse(b), multiply(scale, b));
}

// XYZ (D65) -> linear sRGB of munsell.js 1.1.6 / dufy. Its white is (0.9504692, 1, 1.0889441),
// not the D65 white above, so it sends munsell.js's D65 white to (0.99988, 1.00004, 0.99997):
// munsell.js's greys are tinted by up to 1.6e-4 Y.
const Matrix3 kDufyXyzToSrgb{{{3.240646461582504, -1.537229731776316, -0.49856099408961585},
                              {-0.969260718909152, 1.876000564872059, 0.04155578980259398},
                              {0.05563672378977863, -0.2040013205625215, 1.0570977520057931}}};

Matrix3 make_xyz_to_srgb() {
    // Correct only the Y column so that the D65 white maps onto the neutral axis:
    //   M' = M + e (0, 1, 0),  e = k (1, 1, 1) - M w,  k = (max(M w) + min(M w)) / 2.
    // Every Munsell colour of value V has the Y of the grey N V, so the change for any colour is
    // e Y: |e| <= 7.9e-5 (k = 0.99996), i.e. within 8.1e-5 of munsell.js everywhere, while
    // N V is exactly grey (R = G = B = k Y).
    Matrix3 m = kDufyXyzToSrgb;
    const Vec3 w = mul(m, kWhiteD65);
    const double k = 0.5 * (std::max({w.x, w.y, w.z}) + std::min({w.x, w.y, w.z}));
    for (int r = 0; r < 3; ++r) m[r][1] += k - w[r];
    return m;
}

}  // namespace

double cie_f(double t) {
    // The exponent is the double nearest 1/3, as munsell.js uses (pow, not cbrt).
    return t > kEpsilon ? std::pow(t, 0.3333333333333333) : kKappaOver116 * t + kOffset;
}

Vec3 lab_to_lchab(const Vec3& lab) {
    const double c = std::sqrt(lab.y * lab.y + lab.z * lab.z);
    double h = std::fmod(std::atan2(lab.z, lab.y) * kDegPerRad, 360.0);
    if (h < 0) h += 360.0;
    return {lab.x, c, h};
}

Vec3 lchab_to_lab(const Vec3& lch) {
    const double rad = lch.z * (2.0 * kPi / 360.0);
    return {lch.x, lch.y * std::cos(rad), lch.y * std::sin(rad)};
}

Vec3 lab_to_xyz(const Vec3& lab, const Vec3& white) {
    // fy = (L* + 16) / 116, fx = fy + a*/500, fz = fy - b*/200.
    const double fy = (lab.x + 16.0) / 116.0;
    const double fx = fy + lab.y * 0.002;
    const double fz = fy - lab.z * 0.005;
    return {cie_f_inverse(fx) * white.x, cie_f_inverse(fy) * white.y, cie_f_inverse(fz) * white.z};
}

Vec3 xyz_to_lab(const Vec3& xyz, const Vec3& white) {
    const double fx = cie_f(xyz.x / white.x), fy = cie_f(xyz.y / white.y),
                 fz = cie_f(xyz.z / white.z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Vec3 mul(const Matrix3& m, const Vec3& v) {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

const Matrix3& bradford_c_to_d65() {
    static const Matrix3 m = make_bradford_c_to_d65();
    return m;
}
const Matrix3& xyz_d65_to_linear_srgb() {
    static const Matrix3 m = make_xyz_to_srgb();
    return m;
}
const Matrix3& linear_srgb_to_xyz_d65() {
    static const Matrix3 m = inverse(make_xyz_to_srgb());
    return m;
}

Vec3 xyz_c_to_d65(const Vec3& xyz_c) { return mul(bradford_c_to_d65(), xyz_c); }
Vec3 xyz_to_linear_srgb(const Vec3& xyz_d65) { return mul(xyz_d65_to_linear_srgb(), xyz_d65); }
Vec3 linear_srgb_to_xyz(const Vec3& rgb) { return mul(linear_srgb_to_xyz_d65(), rgb); }

double srgb_encode(double x) {
    if (x > 0.0031308) return std::pow(x, 1.0 / 2.4) * 1.055 - 0.055;
    if (x < -0.0031308) return -std::pow(-x, 1.0 / 2.4) * 1.055 + 0.055;
    return x * 12.92;
}

double srgb_decode(double x) {
    constexpr double kKnee = 0.0031308 * 12.92;
    if (x > kKnee) return std::pow((0.055 + x) / 1.055, 2.4);
    if (x < -kKnee) return -std::pow((0.055 - x) / 1.055, 2.4);
    return x / 12.92;
}

std::array<int, 3> linear_to_srgb8(const Vec3& rgb) {
    auto q = [](double x) {
        const double r = std::floor(srgb_encode(x) * 255.0 + 0.5);  // Math.round: half up
        return static_cast<int>(std::clamp(r, 0.0, 255.0));
    };
    return {q(rgb.x), q(rgb.y), q(rgb.z)};
}

}  // namespace iamatree::color
