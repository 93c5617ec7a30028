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
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

    // sample() of four values at once: the same operations in SSE2 lanes, so the same bits; the
    // table lookups stay scalar.
    void sample4(const float u[4], float out[4]) const {
#if defined(__SSE2__)
        const __m128 uu = _mm_loadu_ps(u), one = _mm_set1_ps(1.0f), two = _mm_set1_ps(2.0f);
        const __m128 negative = _mm_cmplt_ps(uu, _mm_set1_ps(0.5f));
        const __m128 v = _mm_or_ps(_mm_and_ps(negative, _mm_sub_ps(one, _mm_mul_ps(two, uu))),
                                   _mm_andnot_ps(negative, _mm_sub_ps(_mm_mul_ps(two, uu), one)));
        const __m128 t = _mm_mul_ps(v, _mm_set1_ps(static_cast<float>(kInverse)));
        const __m128i last = _mm_set1_epi32(kInverse - 1), truncated = _mm_cvttps_epi32(t);
        const __m128i over = _mm_cmpgt_epi32(truncated, last);
        const __m128i j =
            _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, truncated));
        alignas(16) int k[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(k), j);
        const __m128 lo =
            _mm_set_ps(m_inverse[k[3]], m_inverse[k[2]], m_inverse[k[1]], m_inverse[k[0]]);
        const __m128 hi = _mm_set_ps(m_inverse[k[3] + 1], m_inverse[k[2] + 1], m_inverse[k[1] + 1],
                                     m_inverse[k[0] + 1]);
        const __m128 x =
            _mm_add_ps(lo, _mm_mul_ps(_mm_sub_ps(hi, lo), _mm_sub_ps(t, _mm_cvtepi32_ps(j))));
        _mm_storeu_ps(out, _mm_xor_ps(x, _mm_and_ps(negative, _mm_set1_ps(-0.0f))));  // ±x
#else
        for (int i = 0; i < 4; ++i) out[i] = sample(u[i]);
#endif
    }

private:
    static constexpr int kInverse = 4096;
    float m_inverse[kInverse + 1];  // offset x where ∫_0^x w / ∫_0^r w = j / kInverse
};

}  // namespace iamatree::render
