#pragma once
// Small float helpers shared by the BSDFs and the lights (one definition, inlined in the hot loop).
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/math.h"

namespace iamatree::render {

inline constexpr float kPiF = static_cast<float>(kPi);
inline constexpr float kInvPi = 1.0f / kPiF;

// Rec.709 luminance of a linear RGB triple (Russian roulette, sampling weights).
inline float luminance(const Vec3f& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// c ? a : b without a branch, for conditions that are random per sample (a branch would be
// mispredicted about half the time; GCC keeps a plain ?: on floats as a branch). Exact: the
// result is one of the two operands, bit for bit.
inline float select(bool c, float a, float b) {
    const std::uint32_t m = 0u - static_cast<std::uint32_t>(c);
    return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & m) |
                                (std::bit_cast<std::uint32_t>(b) & ~m));
}

// Branch-free orthonormal basis around unit n (Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited"): t, b, n right-handed.
inline void orthonormal_basis(const Vec3f& n, Vec3f& t, Vec3f& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float bb = n.x * n.y * a;
    t = Vec3f(1.0f + sign * n.x * n.x * a, sign * bb, -sign * n.x);
    b = Vec3f(bb, sign + n.y * n.y * a, -n.y);
}

}  // namespace iamatree::render
