#include "image/filter.h"

#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace iamatree::image {

float Filter::evaluate_1d(float x) const {
    const float ax = std::fabs(x);
    if (ax > radius) return 0.0f;
    switch (kind) {
        case FilterKind::Box:
            return 1.0f;
        case FilterKind::Triangle:  // w(x) = 1 - |x|/r
            return 1.0f - ax / radius;
        case FilterKind::Gaussian: {  // w(x) = exp(-x²/2σ²) - exp(-r²/2σ²), σ = r/3 (pbrt-style)
            const float sigma = radius / 3.0f;
            const float k = 1.0f / (2.0f * sigma * sigma);
            return std::exp(-x * x * k) - std::exp(-radius * radius * k);
        }
        case FilterKind::BlackmanHarris: {
            // 4-term Blackman-Harris window over [-r, r]: t = x/(2r) + 1/2,
            // w = 0.35875 - 0.48829 cos 2πt + 0.14128 cos 4πt - 0.01168 cos 6πt
            const float t = x / (2.0f * radius) + 0.5f;
            const float a = 2.0f * static_cast<float>(kPi) * t;
            return 0.35875f - 0.48829f * std::cos(a) + 0.14128f * std::cos(2.0f * a) -
                   0.01168f * std::cos(3.0f * a);
        }
    }
    return 0.0f;
}

}  // namespace iamatree::image
