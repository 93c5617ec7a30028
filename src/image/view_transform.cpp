#include "image/view_transform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace iamatree::image {

float srgb_oetf(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

namespace {
float aces_fit(float x) {  // Narkowicz 2015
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
        out[c] = srgb_oetf(kind == ViewKind::Filmic ? aces_fit(v) : v);
    }
    return out;
}

std::string ViewTransform::describe() const {
    char buf[96];
    std::snprintf(
        buf, sizeof buf, "%s, exposure %+.2f EV",
        kind == ViewKind::Filmic ? "filmic (Narkowicz ACES fit) + sRGB OETF" : "sRGB OETF",
        exposure_ev);
    return buf;
}

}  // namespace iamatree::image
