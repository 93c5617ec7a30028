#pragma once
// Gamut mapping into linear Rec.709 reflectances [0, 1]^3 by reducing Munsell chroma at constant
// hue and value (never by clipping channels independently, which would shift hue and value).
#include "core/math.h"

namespace iamatree::color {

// Tolerance on the unit cube: rounding noise of the matrices (about 1e-15) must not flip a
// colour such as N 10 (= exactly white) out of gamut.
inline constexpr double kGamutTolerance = 1e-9;

bool in_unit_cube(const Vec3& rgb, double tolerance = kGamutTolerance);

struct GamutMapped {
    Vec3 linear;           // the mapped colour, each channel in [0, 1]
    double chroma = 0.0;   // the chroma it was reached at (== input chroma when in gamut)
    bool in_gamut = true;  // whether the input colour was already inside
};

// Largest chroma c' in [0, chroma] whose colour is inside (to 1e-12 chroma), by a bracketing
// root search on the chroma at constant hue and value (Illinois regula falsi with bisection
// steps): the result lies on the gamut boundary for out-of-gamut input. The
// neutral of every value 0..10 is inside (N 10 = 0.99996 grey), so the search always has an inside
// end; should it not (a future matrix), the neutral is clamped, which keeps a grey grey.
// Residual noise below kGamutTolerance is clamped.
GamutMapped map_to_gamut(double hue100, double value, double chroma);

}  // namespace iamatree::color
