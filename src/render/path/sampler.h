#pragma once
// Counter-based sampler: every value is a pure function of (seed, frame, pixel, sample index,
// dimension), so any thread count or tile order gives the same numbers, and each path vertex
// uses fixed dimensions (camera 0-3, vertex k at 4 + 8k) so light-enabled and light-disabled
// renders trace exactly the same paths.
//
// The first kSobolDims dimensions (the camera and the first two path vertices — where
// stratification pays) come in pairs from the shuffled, Owen-scrambled 2D Sobol sequence of
// Burley, "Practical Hash-based Owen Scrambling" (JCGT 2020), also the basis of Cycles'
// Sobol-Burley sampler: each pair of a pixel's first 2^m samples forms a (0,m,2)-net (one point in
// every elementary interval), independent scrambles per (pixel, pair) decorrelate the pairs.
// Deeper dimensions are plain hashes (white noise), where stratification gains little.
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/math.h"
#include "core/rng.h"

namespace iamatree::render {

// Dimension layout (documented in docs/RENDERING.md); the shutter time is apart (Sampler::time).
// Each vertex's dimensions form 4 pairs: sun NEE (2), sky NEE (2), BSDF direction (2), BSDF lobe +
// Russian roulette (2).
inline constexpr std::uint32_t kCameraDims = 4;  // film xy, lens uv
inline constexpr std::uint32_t kVertexDims = 8;
inline constexpr std::uint32_t kSobolDims = kCameraDims + 2 * kVertexDims;

namespace sobol {
inline constexpr std::uint32_t reverse_bits(std::uint32_t x) {  // bits within bytes, then bswap
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4);
    return __builtin_bswap32(x);
}
// reverse_bits of both halves of a 64-bit word in one pass (the 64-bit bswap also swaps the
// halves back): the two coordinates of a pair for the price of one reversal.
inline constexpr std::uint64_t reverse_bits_halves(std::uint64_t x) {
    x = ((x >> 1) & 0x5555555555555555ull) | ((x & 0x5555555555555555ull) << 1);
    x = ((x >> 2) & 0x3333333333333333ull) | ((x & 0x3333333333333333ull) << 2);
    x = ((x >> 4) & 0x0F0F0F0F0F0F0F0Full) | ((x & 0x0F0F0F0F0F0F0F0Full) << 4);
    x = __builtin_bswap64(x);
    return (x >> 32) | (x << 32);
}
// Laine-Karras style hash in which every output bit depends only on the same or lower input
// bits: applied to bit-reversed values, reverse(LK(reverse(x))) is a nested uniform (Owen)
// scramble.
inline constexpr std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}
// Second Sobol dimension (the first is the bit-reversed index): x = Σ bit_k(i) v_k with
// v_0 = 2^31, v_{k+1} = v_k ^ (v_k >> 1).
inline constexpr std::uint32_t second_dimension(std::uint32_t i) {
    std::uint32_t r = 0;
    for (std::uint32_t v = 1u << 31; i != 0; i >>= 1, v ^= v >> 1)
        if (i & 1u) r ^= v;
    return r;
}
// reverse_bits(second_dimension(i)) by bytes of i (the map is linear over GF(2)): four lookups
// instead of a 32-step loop, already bit-reversed for the Owen scramble that follows.
struct SecondDimensionTables {
    std::uint32_t byte[4][256];
};
inline constexpr SecondDimensionTables make_second_dimension_tables() {
    SecondDimensionTables t{};
    for (int k = 0; k < 4; ++k)
        for (std::uint32_t b = 0; b < 256; ++b)
            t.byte[k][b] = reverse_bits(second_dimension(b << (8 * k)));
    return t;
}
inline constexpr SecondDimensionTables kSecondDimension = make_second_dimension_tables();
inline std::uint32_t reversed_second_dimension(std::uint32_t i) {
    return kSecondDimension.byte[0][i & 255u] ^ kSecondDimension.byte[1][(i >> 8) & 255u] ^
           kSecondDimension.byte[2][(i >> 16) & 255u] ^ kSecondDimension.byte[3][i >> 24];
}
inline constexpr float to_unit(std::uint32_t x) {
    return static_cast<float>(x >> 8) * 0x1p-24f;
}  // [0,1), 24 bits

#if defined(__SSE2__)
// The same operations on four 32-bit lanes (integer arithmetic and exact conversions, so the
// same bits as the scalar ones). SSE2 has no 32-bit multiply: two pmuludq per product.
namespace sse2 {
inline __m128i mul(__m128i a, __m128i c) {  // lane-wise a·c mod 2^32; c: one constant in all lanes
    const __m128i even = _mm_mul_epu32(a, c), odd = _mm_mul_epu32(_mm_srli_epi64(a, 32), c);
    return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                              _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)));
}
inline __m128i laine_karras(__m128i x, __m128i seed) {
    x = _mm_add_epi32(x, seed);
    x = _mm_xor_si128(x, mul(x, _mm_set1_epi32(0x6c50b47c)));
    x = _mm_xor_si128(x, mul(x, _mm_set1_epi32(static_cast<int>(0xb82f1e52u))));
    x = _mm_xor_si128(x, mul(x, _mm_set1_epi32(static_cast<int>(0xc7afe638u))));
    x = _mm_xor_si128(x, mul(x, _mm_set1_epi32(static_cast<int>(0x8d22f6e6u))));
    return x;
}
inline __m128i swap_bits(__m128i x, int shift, int mask) {
    const __m128i m = _mm_set1_epi32(mask);
    return _mm_or_si128(_mm_and_si128(_mm_srli_epi32(x, shift), m),
                        _mm_slli_epi32(_mm_and_si128(x, m), shift));
}
inline __m128i reverse_bits(__m128i x) {
    x = swap_bits(x, 1, 0x55555555);
    x = swap_bits(x, 2, 0x33333333);
    x = swap_bits(x, 4, 0x0F0F0F0F);
    x = _mm_or_si128(_mm_slli_epi32(x, 16), _mm_srli_epi32(x, 16));  // the halves, then the bytes
    return _mm_or_si128(_mm_slli_epi16(x, 8), _mm_srli_epi16(x, 8));
}
inline __m128 to_unit(__m128i x) {
    return _mm_mul_ps(_mm_cvtepi32_ps(_mm_srli_epi32(x, 8)), _mm_set1_ps(0x1p-24f));
}
inline __m128i lanes(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    return _mm_set_epi32(static_cast<int>(d), static_cast<int>(c), static_cast<int>(b),
                         static_cast<int>(a));
}
}  // namespace sse2
#endif
}  // namespace sobol

// The per-(pixel, pair) scramble seeds: they do not depend on the sample, so the pixel loop
// computes them once for all of a pixel's samples (two mix64 rounds per pair).
struct SobolSeeds {
    static constexpr std::uint32_t kPairs = kSobolDims / 2;
    std::uint32_t index[kPairs], x[kPairs], y[kPairs];
    explicit SobolSeeds(std::uint64_t pixel_key) {
        for (std::uint32_t p = 0; p < kPairs; ++p) seeds(pixel_key, p, index[p], x[p], y[p]);
    }
    static void seeds(std::uint64_t pixel_key, std::uint32_t pair, std::uint32_t& si,
                      std::uint32_t& sx, std::uint32_t& sy) {
        const std::uint64_t h = mix64(pixel_key + 0xd1b54a32d192ed03ULL * (pair + 1));
        si = static_cast<std::uint32_t>(h);
        sx = static_cast<std::uint32_t>(h >> 32);
        sy = static_cast<std::uint32_t>(mix64(h));
    }
};

class Sampler {
public:
    Sampler() = default;  // placeholder, assigned before use
    // frame_key: the frame number, or 0 with --lock-seed (same noise pattern every frame).
    Sampler(std::uint64_t seed, std::uint64_t frame_key, std::uint64_t pixel, std::uint64_t sample)
        : Sampler(pixel_key(seed, frame_key, pixel), sample) {}
    // The same, with the pixel's key computed once for all its samples (8 mix64 rounds).
    static std::uint64_t pixel_key(std::uint64_t seed, std::uint64_t frame_key,
                                   std::uint64_t pixel) {
        return hash_words({seed, static_cast<std::uint64_t>(RngPurpose::Render), frame_key, pixel});
    }
    // seeds: SobolSeeds(pixel_key), shared by the pixel's samples (nullptr: computed per use).
    Sampler(std::uint64_t pixel_key, std::uint64_t sample, const SobolSeeds* seeds = nullptr)
        : m_pixel_key(pixel_key),
          m_sample(sample),
          m_seeds(seeds),
          m_reversed_sample(sobol::reverse_bits(static_cast<std::uint32_t>(sample))) {}
    // The same, with reverse_bits(sample) already at hand (sobol_pairs4 computes it).
    Sampler(std::uint64_t pixel_key, std::uint64_t sample, const SobolSeeds* seeds,
            std::uint32_t reversed_sample)
        : m_pixel_key(pixel_key),
          m_sample(sample),
          m_seeds(seeds),
          m_reversed_sample(reversed_sample) {}

    // The sample's shutter time (motion blur), uniform in [0,1): a 1D Owen-scrambled, shuffled
    // Sobol (van der Corput) point with its own seeds (those of pair kTimePair, which no path
    // dimension uses), so a pixel's first 2^m samples stratify the shutter, and drawing it
    // moves no other dimension: renders without motion blur never draw it and are unchanged.
    float time() const {
        if (m_sample > 0xFFFFFFFFu) {  // beyond the 32-bit sequence: a hash, as deep dimensions
            const std::uint64_t h =
                mix64(m_pixel_key + m_sample * 0x9e3779b97f4a7c15ULL + 0x7f4a7c159e3779b9ULL);
            return static_cast<float>(h >> 40) * 0x1p-24f;
        }
        std::uint32_t seed_index, seed_x, seed_y;
        SobolSeeds::seeds(m_pixel_key, kTimePair, seed_index, seed_x, seed_y);
        const std::uint32_t i = shuffled_index(seed_index);
        return sobol::to_unit(sobol::reverse_bits(sobol::laine_karras(i, seed_x)));
    }
    static constexpr std::uint32_t kTimePair = 0x7FFFFFFFu;

    void set_dimension(std::uint32_t d) { m_dim = d; }
    // Uniform in [0,1) with 24 bits (exactly representable floats, never 1).
    float next() { return value(m_dim++); }
    Vec2f next2() {
        const std::uint32_t d = m_dim;
        if ((d & 1u) == 0 && is_sobol(d)) {  // a whole pair at once
            m_dim += 2;
            Vec2f v;
            sobol_pair(d >> 1, v.x, v.y);
            return v;
        }
        const float a = next();
        return {a, next()};
    }

private:
    // Sobol dimensions: the first kSobolDims, for sample indices that fit the 32-bit sequence.
    bool is_sobol(std::uint32_t d) const { return d < kSobolDims && m_sample <= 0xFFFFFFFFu; }
    void pair_seeds(std::uint32_t pair, std::uint32_t& seed_index, std::uint32_t& seed_x,
                    std::uint32_t& seed_y) const {
        if (m_seeds) {
            seed_index = m_seeds->index[pair];
            seed_x = m_seeds->x[pair];
            seed_y = m_seeds->y[pair];
        } else {
            SobolSeeds::seeds(m_pixel_key, pair, seed_index, seed_x, seed_y);
        }
    }
    // Shuffle: a nested scramble of the index maps each aligned block of 2^m indices onto an
    // aligned block, so the first 2^m samples stay a net; then scramble each coordinate.
    // (Owen scrambles written out, with the reversals shared: m_reversed_sample is reverse(k).)
    std::uint32_t shuffled_index(std::uint32_t seed_index) const {
        return sobol::reverse_bits(sobol::laine_karras(m_reversed_sample, seed_index));
    }
    void sobol_pair(std::uint32_t pair, float& x, float& y) const {
        std::uint32_t seed_index, seed_x, seed_y;
        pair_seeds(pair, seed_index, seed_x, seed_y);
        const std::uint32_t i = shuffled_index(seed_index);
        // Both coordinates' final reversals in one 64-bit pass: x in the low half, y in the high.
        const std::uint64_t r = sobol::reverse_bits_halves(
            sobol::laine_karras(i, seed_x) | static_cast<std::uint64_t>(sobol::laine_karras(
                                                 sobol::reversed_second_dimension(i), seed_y))
                                                 << 32);
        x = sobol::to_unit(static_cast<std::uint32_t>(r));
        y = sobol::to_unit(static_cast<std::uint32_t>(r >> 32));
    }

    float value(std::uint32_t d) {
        if (!is_sobol(d)) {
            // One SplitMix64 round over a Weyl-style combination (as the SplitMix generator does).
            const std::uint64_t h = mix64(m_pixel_key + m_sample * 0x9e3779b97f4a7c15ULL +
                                          (d + 1) * 0xd1b54a32d192ed03ULL);
            return static_cast<float>(h >> 40) * 0x1p-24f;
        }
        // A single dimension: only its own coordinate of the pair (the integrator draws the
        // lobe choice alone at the Sobol vertices; the roulette half is never used there).
        std::uint32_t seed_index, seed_x, seed_y;
        pair_seeds(d >> 1, seed_index, seed_x, seed_y);
        const std::uint32_t i = shuffled_index(seed_index);
        return sobol::to_unit(sobol::reverse_bits(
            (d & 1u) ? sobol::laine_karras(sobol::reversed_second_dimension(i), seed_y)
                     : sobol::laine_karras(i, seed_x)));
    }

    std::uint64_t m_pixel_key = 0;
    std::uint64_t m_sample = 0;
    const SobolSeeds* m_seeds = nullptr;
    std::uint32_t m_reversed_sample = 0;
    std::uint32_t m_dim = 0;
};

// Pair `pair` (dimensions 2·pair, 2·pair + 1 < kSobolDims) of samples first, ..., first + 3 of
// a pixel: (x[j], y[j]) = Sampler(pixel_key, first + j, &seeds) at dimension 2·pair, next2().
// The pixel loop's film pair, four samples at a time: in SSE2 lanes the Laine–Karras rounds and
// bit reversals cost less than four scalar pairs (SSE2 has no 32-bit multiply: two pmuludq
// instead); only the second dimension's table lookups stay scalar. Integer operations and
// exact conversions: the same bits as the scalar sampler (sampler_test). reversed: if given,
// also sobol::reverse_bits of the four (32-bit) sample indices.
inline void sobol_pairs4(std::uint64_t pixel_key, const SobolSeeds& seeds, std::uint32_t pair,
                         std::uint64_t first, float x[4], float y[4],
                         std::uint32_t* reversed = nullptr) {
#if defined(__SSE2__)
    if (first + 3 <= 0xFFFFFFFFu && pair < SobolSeeds::kPairs) {
        namespace v = sobol::sse2;
        const auto k = static_cast<std::uint32_t>(first);
        const __m128i reversed_samples = v::reverse_bits(v::lanes(k, k + 1, k + 2, k + 3));
        if (reversed) _mm_storeu_si128(reinterpret_cast<__m128i*>(reversed), reversed_samples);
        const __m128i index = v::reverse_bits(
            v::laine_karras(reversed_samples, _mm_set1_epi32(static_cast<int>(seeds.index[pair]))));
        alignas(16) std::uint32_t i[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(i), index);
        const __m128i second = v::lanes(
            sobol::reversed_second_dimension(i[0]), sobol::reversed_second_dimension(i[1]),
            sobol::reversed_second_dimension(i[2]), sobol::reversed_second_dimension(i[3]));
        _mm_storeu_ps(x, v::to_unit(v::reverse_bits(v::laine_karras(
                             index, _mm_set1_epi32(static_cast<int>(seeds.x[pair]))))));
        _mm_storeu_ps(y, v::to_unit(v::reverse_bits(v::laine_karras(
                             second, _mm_set1_epi32(static_cast<int>(seeds.y[pair]))))));
        return;
    }
#endif
    for (std::uint64_t j = 0; j < 4; ++j) {
        Sampler sampler(pixel_key, first + j, &seeds);
        sampler.set_dimension(2 * pair);
        const Vec2f u = sampler.next2();
        x[j] = u.x;
        y[j] = u.y;
        if (reversed) reversed[j] = sobol::reverse_bits(static_cast<std::uint32_t>(first + j));
    }
}

}  // namespace iamatree::render
