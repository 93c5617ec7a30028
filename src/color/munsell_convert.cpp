#include "color/munsell_convert.h"

#include <algorithm>
#include <cmath>

#include "color/cie.h"
#include "color/munsell_data.h"
#include "color/value_y.h"

namespace iamatree::color {
namespace {

// JavaScript-style modulo into [0, divisor).
double mod(double a, double b) {
    const double x = std::fmod(a, b);
    return x >= 0 ? x : x + b;
}

// Counter-clockwise lerp from theta1 to theta2 on a circle of `perimeter` (munsell.js
// circularLerp): stays inside the arc for amount in [0, 1].
double circular_lerp(double amount, double theta1, double theta2, double perimeter) {
    const double t1 = mod(theta1, perimeter), t2 = mod(theta2, perimeter);
    if (amount == 1.0) return t2;
    const double res = t1 * (1.0 - amount) + (t1 > t2 ? t2 + perimeter : t2) * amount;
    return res >= perimeter ? std::min(res - perimeter, t2) : res;
}

Vec3 polar_lab(double lstar, double cstar, double hab) { return lchab_to_lab({lstar, cstar, hab}); }

// Grid cell: hue40 in 0..39, scaled value in 0..10 (0..5 dark), half chroma any integer >= 0.
Vec3 lch_grid(int hue40, int scaled_value, int half_chroma, bool dark) {
    const RenotationTables& t = renotation_tables();
    const LchEntry& e25 = dark ? t.dark[hue40][scaled_value][25] : t.main[hue40][scaled_value][25];
    const double l = dark ? t.lstar_dark[scaled_value] : t.lstar[scaled_value];
    if (half_chroma <= 25) {
        const LchEntry& e = dark ? t.dark[hue40][scaled_value][half_chroma]
                                 : t.main[hue40][scaled_value][half_chroma];
        return {l, e.cstar, e.hab};
    }
    // Beyond the data: C* grows linearly with chroma at the chroma-50 hue angle.
    return {l, e25.cstar * (half_chroma / 25.0), e25.hab};
}

// Value and chroma on the grid, hue anywhere.
Vec3 lch_value_chroma_grid(double hue40, int scaled_value, int half_chroma, bool dark) {
    const int hue1 = static_cast<int>(std::floor(hue40));
    const int hue2 = static_cast<int>(mod(std::ceil(hue40), 40.0));
    const Vec3 a = lch_grid(hue1, scaled_value, half_chroma, dark);
    if (hue1 == hue2) return a;
    const Vec3 b = lch_grid(hue2, scaled_value, half_chroma, dark);
    const double h1 = a.z, h2 = b.z;
    if (h1 == h2 || mod(h2 - h1, 360.0) >= 180.0) return a;
    const double h = circular_lerp(hue40 - hue1, h1, h2, 360.0);
    const double span = mod(h2 - h1, 360.0);
    const double c = a.y * mod(h2 - h, 360.0) / span + b.y * mod(h - h1, 360.0) / span;
    return {a.x, c, h};
}

// Value on the grid, hue and chroma anywhere.
Vec3 lch_value_grid(double hue40, int scaled_value, double half_chroma, bool dark) {
    const double c1 = std::floor(half_chroma), c2 = std::ceil(half_chroma);
    if (c1 == c2) return lch_value_chroma_grid(hue40, scaled_value, static_cast<int>(c1), dark);
    const Vec3 p = lch_value_chroma_grid(hue40, scaled_value, static_cast<int>(c1), dark);
    const Vec3 q = lch_value_chroma_grid(hue40, scaled_value, static_cast<int>(c2), dark);
    const Vec3 lp = polar_lab(p.x, p.y, p.z), lq = polar_lab(q.x, q.y, q.z);
    const double a = lp.y * (c2 - half_chroma) + lq.y * (half_chroma - c1);
    const double b = lp.z * (c2 - half_chroma) + lq.z * (half_chroma - c1);
    return lab_to_lchab({p.x, a, b});
}

Vec3 lch_general(double hue40, double scaled_value, double half_chroma, bool dark) {
    const double value = dark ? scaled_value * 0.2 : scaled_value;
    const double v1 = std::floor(scaled_value), v2 = std::ceil(scaled_value);
    const double lstar = munsell_value_to_lstar(value);
    if (v1 == v2) return lch_value_grid(hue40, static_cast<int>(v1), half_chroma, dark);
    if (v1 == 0.0) {
        // Darker than the first non-black grid value: keep its chroma and hue (LCHab hue and chroma
        // roughly follow Munsell's there) with the colour's own L*.
        const Vec3 p = lch_value_grid(hue40, 1, half_chroma, dark);
        return {lstar, p.y, p.z};
    }
    const Vec3 p = lch_value_grid(hue40, static_cast<int>(v1), half_chroma, dark);
    const Vec3 q = lch_value_grid(hue40, static_cast<int>(v2), half_chroma, dark);
    const Vec3 lp = polar_lab(p.x, p.y, p.z), lq = polar_lab(q.x, q.y, q.z);
    const double l1 = p.x, l2 = q.x;
    const double a = lp.y * (l2 - lstar) / (l2 - l1) + lq.y * (lstar - l1) / (l2 - l1);
    const double b = lp.z * (l2 - lstar) / (l2 - l1) + lq.z * (lstar - l1) / (l2 - l1);
    return lab_to_lchab({lstar, a, b});
}

}  // namespace

Vec3 munsell_to_lchab(double hue100, double value, double chroma) {
    double hue40 = mod(hue100 * 0.4, 40.0);
    if (hue40 >= 40.0) hue40 = 0.0;  // mod of a tiny negative number rounds up to 40
    const double v = std::clamp(value, 0.0, 10.0);
    // Chroma beyond 2e6 is meaningless; the cap keeps the integer grid indices defined.
    const double half_chroma = std::clamp(chroma, 0.0, 2e6) * 0.5;
    if (value >= 1.0) return lch_general(hue40, v, half_chroma, false);
    return lch_general(hue40, v * 5.0, half_chroma, true);
}

Vec3 munsell_to_lab(double hue100, double value, double chroma) {
    return lchab_to_lab(munsell_to_lchab(hue100, value, chroma));
}

Vec3 munsell_to_xyz_c(double hue100, double value, double chroma) {
    return lab_to_xyz(munsell_to_lab(hue100, value, chroma), kWhiteC);
}

Vec3 munsell_to_xyz_d65(double hue100, double value, double chroma) {
    return xyz_c_to_d65(munsell_to_xyz_c(hue100, value, chroma));
}

Vec3 munsell_to_linear_srgb(double hue100, double value, double chroma) {
    return xyz_to_linear_srgb(munsell_to_xyz_d65(hue100, value, chroma));
}

}  // namespace iamatree::color
