#pragma once
// Filter importance sampling (pbrt-v4's FilterSampler, for non-negative separable filters):
// each sample's offset from the pixel centre is drawn with density ∝ w(dx)·w(dy), so every
// sample has weight 1 and the pixel is the plain mean. Drawing offsets uniformly over the support
// and weighting them instead wastes ~3/4 of the samples for Blackman-Harris at 1.5 px (effective
// sample size (∫w)² / (A ∫w²) ≈ 0.25): 2× the noise at equal spp. The density is w tabulated in
// kBins steps over [0, radius] (mirrored for negative offsets), i.e. the filter as a histogram
// of radius/1024 px bins, sampled by inverting its tabulated CDF.
#include <algorithm>

#include "image/filter.h"

namespace iamatree::render {

class FilterSampler {
public:
    static constexpr int kBins = 1024;
    explicit FilterSampler(const image::Filter& f);  // throws an internal error for a negative filter
    // u in [0,1) -> offset in [-radius, radius], monotone in u (so stratified u stay stratified):
    // u < 1/2 covers [-radius, 0], u >= 1/2 covers [0, radius).
    float sample(float u) const {
        const bool negative = u < 0.5f;
        const float v = negative ? 1.0f - 2.0f * u : 2.0f * u - 1.0f;  // mass from the centre outwards
        const int i = static_cast<int>(std::upper_bound(m_cdf, m_cdf + kBins + 1, v) - m_cdf) - 1;
        const int b = std::clamp(i, 0, kBins - 1);  // m_cdf[b] <= v < m_cdf[b + 1]
        const float width = m_cdf[b + 1] - m_cdf[b];
        const float frac = width > 0.0f ? std::min((v - m_cdf[b]) / width, 1.0f) : 0.5f;
        const float x = m_radius * (static_cast<float>(b) + frac) / static_cast<float>(kBins);
        return negative ? -x : x;
    }

private:
    float m_radius = 0.5f;
    float m_cdf[kBins + 1];  // m_cdf[i] = ∫_0^{x_i} w / ∫_0^r w, x_i = radius·i/kBins
};


}  // namespace iamatree::render
