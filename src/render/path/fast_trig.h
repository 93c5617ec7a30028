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
    const float t = turns * 4.0f;
    const float q = std::floor(t + 0.5f);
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
    const auto quadrant =
        static_cast<std::uint32_t>(static_cast<int>(q - 4.0f * std::floor(q * 0.25f)));
    const std::uint32_t bs = std::bit_cast<std::uint32_t>(sx),
                        bc = std::bit_cast<std::uint32_t>(cx);
    const std::uint32_t swap = (bs ^ bc) & (0u - (quadrant & 1u));  // odd quadrant: swap
    s = std::bit_cast<float>((bs ^ swap) ^ ((quadrant & 2u) << 30));
    c = std::bit_cast<float>((bc ^ swap) ^ (((quadrant + 1u) & 2u) << 30));
}

}  // namespace iamatree::render
