#include "image/view_transform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "image/ocio_view.h"

namespace iamatree::image {

float srgb_oetf(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

namespace {
float aces_narkowicz(float x) {  // Narkowicz 2015, with his 0.6 exposure pre-scale
    x = std::max(0.0f, x * 0.6f);
    return std::clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}
}  // namespace

Vec3f ViewTransform::apply(const Vec3f& linear) const {
    const float scale = static_cast<float>(std::exp2(exposure_ev));
    Vec3f out;
    for (int c = 0; c < 3; ++c) {
        float v = linear[c] * scale;
        if (!std::isfinite(v)) v = 0.0f;
        out[c] = v;
    }
    if (ocio) return ocio->apply(out);
    for (int c = 0; c < 3; ++c)
        out[c] = srgb_oetf(kind == ViewKind::AcesNarkowicz ? aces_narkowicz(out[c]) : out[c]);
    return out;
}

std::string ViewTransform::describe() const {
    const std::string name = ocio ? ocio->describe()
                             : kind == ViewKind::AcesNarkowicz
                                 ? "aces-narkowicz (Narkowicz 2015 ACES fit) + sRGB OETF"
                                 : "sRGB OETF";
    char buf[48];
    std::snprintf(buf, sizeof buf, ", exposure %+.2f EV", exposure_ev);
    return name + buf;
}

}  // namespace iamatree::image
