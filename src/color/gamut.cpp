#include "color/gamut.h"

#include <algorithm>

#include "color/munsell_convert.h"

namespace iamatree::color {

bool in_unit_cube(const Vec3& rgb, double tol) {
    return rgb.x >= -tol && rgb.y >= -tol && rgb.z >= -tol && rgb.x <= 1.0 + tol &&
           rgb.y <= 1.0 + tol && rgb.z <= 1.0 + tol;
}

namespace {
Vec3 clamp01(const Vec3& v) {
    return {std::clamp(v.x, 0.0, 1.0), std::clamp(v.y, 0.0, 1.0), std::clamp(v.z, 0.0, 1.0)};
}
}  // namespace

GamutMapped map_to_gamut(double hue100, double value, double chroma) {
    chroma = std::max(0.0, chroma);
    const Vec3 rgb = munsell_to_linear_srgb(hue100, value, chroma);
    if (in_unit_cube(rgb)) return {clamp01(rgb), chroma, true};

    const Vec3 grey = munsell_to_linear_srgb(hue100, value, 0.0);
    if (!in_unit_cube(grey)) return {clamp01(grey), 0.0, false};

    // g(c) = how far the colour at chroma c sticks out of the cube, minus the tolerance:
    //   g = max(r - 1, g - 1, b - 1, -r, -g, -b) - tol;  inside <=> g <= 0.
    // g is continuous and piecewise smooth in c; its root is found by the Illinois variant of
    // regula falsi (superlinear), with a bisection step whenever the secant leaves the bracket.
    auto excess = [](const Vec3& v) {
        return std::max({v.x - 1.0, v.y - 1.0, v.z - 1.0, -v.x, -v.y, -v.z}) - kGamutTolerance;
    };
    double lo = 0.0, hi = chroma;  // invariant: lo inside, hi outside
    double g_lo = excess(grey), g_hi = excess(rgb);
    Vec3 best = grey;
    int side = 0;
    for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, chroma); ++i) {
        double c = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        if (!(c > lo && c < hi) || i % 8 == 7) c = 0.5 * (lo + hi);  // guaranteed progress
        const Vec3 v = munsell_to_linear_srgb(hue100, value, c);
        const double g = excess(v);
        if (g <= 0.0) {
            lo = c;
            g_lo = g;
            best = v;
            if (side == -1) g_hi *= 0.5;  // Illinois: halve the stale end
            side = -1;
        } else {
            hi = c;
            g_hi = g;
            if (side == +1) g_lo *= 0.5;
            side = +1;
        }
    }
    return {clamp01(best), lo, false};
}

}  // namespace iamatree::color
