#pragma once
// CIE colorimetry used by the Munsell chain, in double precision. Constants follow munsell.js 1.1.6
// (which follows dufy) so conversions agree with it to rounding:
//   white points (Y = 1): C = (0.9807171421603395, 1, 1.182248923134197),
//                         D65 = (0.950428061568676, 1, 1.08891545904089)
//   chromatic adaptation: Bradford,  M = B^-1 diag(B w_D65 / B w_C) B
//   XYZ -> linear Rec.709: munsell.js's (dufy's) matrix with its Y column corrected so that the
//   D65 white above maps to the neutral (k, k, k), k = 0.99996 (see cie.cpp; linear values stay
//   within 8.1e-5 of munsell.js, and N V is exactly grey).
#include <array>

#include "core/math.h"

namespace iamatree::color {

inline const Vec3 kWhiteC{0.9807171421603395, 1.0, 1.182248923134197};
inline const Vec3 kWhiteD65{0.950428061568676, 1.0, 1.08891545904089};

// CIE f(t) = t^(1/3) for t > (6/29)^3, else t (29/6)^2 / 3 + 4/29.
double cie_f(double t);

// (L*, a*, b*) <-> (L*, C*ab, hab in degrees [0, 360)).
Vec3 lab_to_lchab(const Vec3& lab);
Vec3 lchab_to_lab(const Vec3& lch);
// CIELAB <-> XYZ relative to `white` (Y_white = 1).
Vec3 lab_to_xyz(const Vec3& lab, const Vec3& white);
Vec3 xyz_to_lab(const Vec3& xyz, const Vec3& white);

// Row-major 3x3 (m[row][col]) and matrix * vector, so the constants read as written.
using Matrix3 = std::array<std::array<double, 3>, 3>;
Vec3 mul(const Matrix3& m, const Vec3& v);

const Matrix3& bradford_c_to_d65();       // XYZ (C) -> XYZ (D65)
const Matrix3& xyz_d65_to_linear_srgb();  // XYZ (D65) -> linear Rec.709 (corrected, see above)
const Matrix3& linear_srgb_to_xyz_d65();
Vec3 xyz_c_to_d65(const Vec3& xyz_c);
Vec3 xyz_to_linear_srgb(const Vec3& xyz_d65);
Vec3 linear_srgb_to_xyz(const Vec3& rgb);

// sRGB transfer (IEC 61966-2-1), odd-extended to negatives like munsell.js:
//   encode: 12.92 x for |x| <= 0.0031308, else sign(x) (1.055 |x|^(1/2.4) - 0.055)
double srgb_encode(double linear);
double srgb_decode(double encoded);
// 8-bit sRGB of a linear colour: round(255 encode(x)) clamped to [0, 255] (round half up).
std::array<int, 3> linear_to_srgb8(const Vec3& rgb);

}  // namespace iamatree::color
