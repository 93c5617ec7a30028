#include "render/path/filter_sampler.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace iamatree::render {

FilterSampler::FilterSampler(const image::Filter& f) {
    const float radius = f.radius;
    std::vector<double> cdf(kBins + 1, 0.0);  // cdf[i] = ∫_0^{x_i} w, x_i = radius·i/kBins
    for (int i = 0; i < kBins; ++i) {
        const float w =
            f.evaluate_1d(radius * (static_cast<float>(i) + 0.5f) / static_cast<float>(kBins));
        IAT_CHECK(w >= 0.0f && std::isfinite(w));  // all our filters are non-negative
        cdf[static_cast<std::size_t>(i) + 1] = cdf[static_cast<std::size_t>(i)] + w;
    }
    const double total = cdf[kBins];
    IAT_CHECK(total > 0.0);
    std::size_t b = 0;
    for (int j = 0; j <= kInverse; ++j) {
        const double target = total * static_cast<double>(j) / kInverse;
        while (b + 1 < static_cast<std::size_t>(kBins) && cdf[b + 1] <= target)
            ++b;  // cdf[b] <= target < cdf[b+1]
        const double width = cdf[b + 1] - cdf[b];
        const double frac = width > 0.0 ? std::min(1.0, (target - cdf[b]) / width) : 0.0;
        m_inverse[j] = static_cast<float>(radius * (static_cast<double>(b) + frac) / kBins);
    }
}

}  // namespace iamatree::render
