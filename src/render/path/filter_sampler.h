#pragma once
// Filter importance sampling (pbrt-v4's FilterSampler, for non-negative separable filters):
// each sample's offset from the pixel centre is drawn with density ∝ w(dx)·w(dy), so every
// sample has weight 1 and the pixel is the plain mean. Drawing offsets uniformly over the support
// and weighting them instead wastes ~3/4 of the samples for Blackman-Harris at 1.5 px (effective
// sample size (∫w)² / (A ∫w²) ≈ 0.25): 2× the noise at equal spp. The density is w tabulated in
// kBins steps over [0, radius] (mirrored for negative offsets), i.e. the filter as a histogram
// of radius/1024 px bins; its inverse CDF is tabulated at 4096 points.
#include <algorithm>
#include <bit>
#include <cstdint>

#include "image/filter.h"
#include "render/path/shading_math.h"

namespace iamatree::render {

class FilterSampler {
public:
    static constexpr int kBins = 1024;
    explicit FilterSampler(
        const image::Filter& f);  // throws an internal error for a negative filter
    // u in [0,1) -> offset in [-radius, radius], monotone in u (so stratified u stay stratified):
    // u < 1/2 covers [-radius, 0], u >= 1/2 covers [0, radius). A lookup and a lerp in the
    // tabulated inverse CDF: a binary search here cost ~15 % of a frame (branch misses).
    float sample(float u) const {
        // The side is random per sample, so it is selected without branches (select, sign bit).
        const bool negative = u < 0.5f;
        const float v =
            select(negative, 1.0f - 2.0f * u, 2.0f * u - 1.0f);  // mass from the centre outwards
        const float t = v * static_cast<float>(kInverse);
        const int j = std::min(static_cast<int>(t), kInverse - 1);
        const float x =
            m_inverse[j] + (m_inverse[j + 1] - m_inverse[j]) * (t - static_cast<float>(j));
        return std::bit_cast<float>(std::bit_cast<std::uint32_t>(x) ^
                                    (static_cast<std::uint32_t>(negative) << 31));  // ±x
    }

private:
    static constexpr int kInverse = 4096;
    float m_inverse[kInverse + 1];  // offset x where ∫_0^x w / ∫_0^r w = j / kInverse
};

}  // namespace iamatree::render
