#include "color/value_y.h"

#include <algorithm>
#include <cmath>

#include "color/cie.h"

namespace iamatree::color {

double munsell_value_to_y(double v) {
    // Horner form of the ASTM D1535 polynomial (percent), scaled to Y = 1 for the white.
    return v * (1.1914 + v * (-0.22533 + v * (0.23352 + v * (-0.020484 + v * 0.00081939)))) * 0.01;
}

double munsell_value_to_lstar(double v) { return 116.0 * cie_f(munsell_value_to_y(v)) - 16.0; }

double y_to_munsell_value(double y) {
    const double y_max = munsell_value_to_y(10.0);
    if (!(y > 0.0)) return 0.0;
    if (y >= y_max) return 10.0;
    // dY/dV of the polynomial; positive on [0, 10], so Newton with a bracket converges.
    auto dy = [](double v) {
        return (1.1914 +
                v * (-0.22533 * 2 + v * (0.23352 * 3 + v * (-0.020484 * 4 + v * 0.00081939 * 5)))) *
               0.01;
    };
    double lo = 0.0, hi = 10.0;
    double v = 10.0 * y / y_max;
    for (int i = 0; i < 100; ++i) {
        const double f = munsell_value_to_y(v) - y;
        if (f > 0.0)
            hi = v;
        else
            lo = v;
        double next = v - f / dy(v);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // keep inside the bracket
        if (std::abs(next - v) < 1e-14) return next;
        v = next;
    }
    return v;
}

}  // namespace iamatree::color
