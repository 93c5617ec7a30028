#pragma once
// Munsell (hue100, value, chroma) -> CIE LCHab under illuminant C, by the inter/extrapolation of
// munsell.js 1.1.6 over the renotation grid (materials/munsell/), then on to XYZ and Rec.709.
//
// Method (one level per coordinate, innermost first):
//  * grid cell (hue40 = 0.4 hue100 integer, value integer, half chroma c/2 integer): the table's
//    (C*, hab); beyond half chroma 25 (chroma 50) C* is extrapolated linearly from the chroma-50
//    entry (C* (c/2)/25, same hab).
//  * between two hues: hab by counter-clockwise circular lerp, C* weighted by the hab distances
//    (C* = C1 d(h2-h)/d(h2-h1) + C2 d(h-h1)/d(h2-h1)); if the two hab coincide or are >= 180 deg
//    apart clockwise, the lower hue's entry is used (as munsell.js does).
//  * between two even chromas: linear in (a*, b*).
//  * between two values: linear in (a*, b*) with weights by L*, where L* of the colour is the
//    ASTM D1535 L* of its value (the grid values use the table's L*). Values < 1 use the dark table
//    (0, 0.2, ..., 1); below 0.2 the chroma and hue of value 0.2 are kept with the true L*.
// Inputs as munsell.js: any hue100 (taken mod 100), value clamped to [0, 10], chroma < 0 -> 0.
#include "core/math.h"

namespace iamatree::color {

Vec3 munsell_to_lchab(double hue100, double value, double chroma);    // (L*, C*ab, hab deg), C
Vec3 munsell_to_lab(double hue100, double value, double chroma);      // (L*, a*, b*), C
Vec3 munsell_to_xyz_c(double hue100, double value, double chroma);    // XYZ, illuminant C, Y_w = 1
Vec3 munsell_to_xyz_d65(double hue100, double value, double chroma);  // Bradford C -> D65
// Linear Rec.709 (D65) before any gamut mapping: channels may lie outside [0, 1].
Vec3 munsell_to_linear_srgb(double hue100, double value, double chroma);

}  // namespace iamatree::color
