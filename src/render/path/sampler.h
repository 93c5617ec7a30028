#pragma once
// Counter-based sampler: sample value = hash(key, dimension), key = hash(seed, Render, frame,
// pixel, sample). No state is shared, so any thread or tile order gives the same numbers, and
// each path vertex uses fixed dimensions (camera 0-3, vertex k at 4 + 8k) so light-enabled and
// light-disabled renders trace exactly the same paths.
#include <cstdint>

#include "core/math.h"
#include "core/rng.h"

namespace iamatree::render {

class Sampler {
public:
    // frame_key: the frame number, or 0 with --lock-seed (same noise pattern every frame).
    Sampler(std::uint64_t seed, std::uint64_t frame_key, std::uint64_t pixel, std::uint64_t sample)
        : m_key(hash_words({seed, static_cast<std::uint64_t>(RngPurpose::Render), frame_key, pixel, sample})) {}

    void set_dimension(std::uint32_t d) { m_dim = d; }
    // Uniform in [0,1) with 24 bits (exactly representable floats, never 1).
    float next() {
        const std::uint64_t h = mix64(m_key ^ (0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(m_dim++) + 1)));
        return static_cast<float>(h >> 40) * 0x1p-24f;
    }
    Vec2f next2() {
        const float a = next();
        return {a, next()};
    }

private:
    std::uint64_t m_key;
    std::uint32_t m_dim = 0;
};

// Dimension layout (documented in docs/RENDERING.md).
inline constexpr std::uint32_t kCameraDims = 4;   // film xy, lens uv
inline constexpr std::uint32_t kVertexDims = 8;   // sun NEE 2, sky NEE 2, BSDF 3, roulette 1

}  // namespace iamatree::render
