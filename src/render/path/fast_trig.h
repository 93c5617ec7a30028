#pragma once
// sin and cos for the sampling routines (light and BSDF directions, lens), computed here rather
// than by libm for two reasons:
//  - speed: the angle is always a fraction of a turn, so the range reduction is exact and cheap
//    (libm's sincosf was ~5 % of a frame's time);
//  - determinism across machines: glibc picks an FMA or a non-FMA variant of sinf/cosf at run
//    time by CPU, and the two may differ in the last bit. These polynomials are plain float
//    arithmetic, compiled without contraction (-ffp-contract=off), so every x86-64 CPU gives
//    the same bits.
#include <bit>
#include <cmath>
#include <cstdint>

namespace iamatree::render {

// s = sin(2π·turns), c = cos(2π·turns), for any finite `turns`; |error| < 3e-7.
inline void sincos_turns(float turns, float& s, float& c) {
    // Quarter-turn reduction: turns·4 is exact, r ∈ [-0.5, 0.5] quarter turns, x ∈ [-π/4, π/4].
    // q = floor(t + 1/2) and the quadrant q mod 4 from one truncation: without SSE4.1 each
    // std::floor is a dozen instructions, and these are the bits of the two floors
    // (q - 4·floor(q/4) for the quadrant) bit for bit (fast_trig_test). t + 1/2 is never -0.
    const float t = turns * 4.0f;
    const float v = t + 0.5f;
    float q;
    std::uint32_t quadrant;
    if (std::fabs(v) < 0x1p23f) {           // always, for sampling angles
        const int i = static_cast<int>(v);  // towards zero
        const int fl = i - static_cast<int>(static_cast<float>(i) > v);  // floor
        q = static_cast<float>(fl);
        quadrant = static_cast<std::uint32_t>(fl) & 3u;
    } else {  // v is already an integer; from 2^30 on a multiple of 4 (and NaN: quadrant 0)
        q = v;
        quadrant =
            std::fabs(v) < 0x1p30f ? static_cast<std::uint32_t>(static_cast<int>(v)) & 3u : 0u;
    }
    const float x = (t - q) * 1.57079632679489662f;
    const float x2 = x * x;
    // Taylor to x⁹ / x⁸: truncation < 1e-9 on [-π/4, π/4]; float rounding dominates.
    const float sx =
        x * (1.0f + x2 * (-1.0f / 6.0f +
                          x2 * (1.0f / 120.0f + x2 * (-1.0f / 5040.0f + x2 * (1.0f / 362880.0f)))));
    const float cx =
        1.0f + x2 * (-0.5f + x2 * (1.0f / 24.0f + x2 * (-1.0f / 720.0f + x2 * (1.0f / 40320.0f))));
    // Quadrant 0..3 selects (s, c) among (sx, cx), (cx, -sx), (-sx, -cx), (-cx, sx): done with
    // bit operations, not a switch, since the quadrant is random (a misprediction 3 times in 4).
    // Swapping and negating are exact, so the bits are those of the switch.
    const std::uint32_t bs = std::bit_cast<std::uint32_t>(sx),
                        bc = std::bit_cast<std::uint32_t>(cx);
    const std::uint32_t swap = (bs ^ bc) & (0u - (quadrant & 1u));  // odd quadrant: swap
    s = std::bit_cast<float>((bs ^ swap) ^ ((quadrant & 2u) << 30));
    c = std::bit_cast<float>((bc ^ swap) ^ (((quadrant + 1u) & 2u) << 30));
}

}  // namespace iamatree::render
