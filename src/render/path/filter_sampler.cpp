#include "render/path/filter_sampler.h"

#include <cmath>
#include <vector>

#include "core/error.h"

namespace iamatree::render {

FilterSampler::FilterSampler(const image::Filter& f) : m_radius(f.radius) {
    double sum = 0.0;
    m_cdf[0] = 0.0f;
    std::vector<double> acc(kBins + 1, 0.0);
    for (int i = 0; i < kBins; ++i) {
        const float w = f.evaluate_1d(m_radius * (static_cast<float>(i) + 0.5f) / static_cast<float>(kBins));
        IAT_CHECK(w >= 0.0f && std::isfinite(w));  // all our filters are non-negative
        sum += w;
        acc[static_cast<std::size_t>(i) + 1] = sum;
    }
    IAT_CHECK(sum > 0.0);
    for (int i = 1; i <= kBins; ++i) m_cdf[i] = static_cast<float>(acc[static_cast<std::size_t>(i)] / sum);
    m_cdf[kBins] = 1.0f;
}

}  // namespace iamatree::render
