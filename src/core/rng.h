#pragma once
// Counter-based randomness. Every stream is a pure function of (seed, purpose, ids...), never of
// a thread or of the order work is done in, so results are identical for any thread count.
// No std::*_distribution anywhere: their output differs between standard libraries.
#include <cstdint>
#include <initializer_list>

namespace iamatree {

// What a random stream is for; part of every key so streams of different purposes never collide.
enum class RngPurpose : std::uint64_t {
    Synth = 1,       // demo performer (synth)
    LeafBirth = 2,   // leaf emitter: position/velocity at birth, keyed by (emitter, leaf index)
    Render = 3,      // path tracer: (frame, pixel, sample)
    StudyOrder = 4,  // perception study: stimulus orders, keyed by (participant or square)
    Test = 99,
};

// SplitMix64 finaliser: a bijective 64-bit mixer with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Hash of an ordered list of 64-bit words.
constexpr std::uint64_t hash_words(std::initializer_list<std::uint64_t> words) {
    std::uint64_t h = 0x6a09e667f3bcc909ULL;
    for (std::uint64_t w : words) h = mix64(h ^ mix64(w));
    return h;
}

// PCG32 (O'Neill), the generator pbrt-v4 uses; state + stream selected by hashing the key.
class Rng {
public:
    constexpr Rng() = default;
    constexpr explicit Rng(std::uint64_t key) { seed(key, mix64(key ^ 0xda3e39cb94b95bdbULL)); }
    // The stream for (seed, purpose, a, b, c).
    static constexpr Rng for_key(std::uint64_t seed, RngPurpose purpose, std::uint64_t a = 0,
                                 std::uint64_t b = 0, std::uint64_t c = 0) {
        return Rng(hash_words({seed, static_cast<std::uint64_t>(purpose), a, b, c}));
    }

    constexpr void seed(std::uint64_t init_state, std::uint64_t sequence) {
        m_state = 0u;
        m_inc = (sequence << 1u) | 1u;
        next_u32();
        m_state += init_state;
        next_u32();
    }

    constexpr std::uint32_t next_u32() {
        std::uint64_t old = m_state;
        m_state = old * 0x5851f42d4c957f2dULL + m_inc;
        auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
    }

    // Uniform in [0, 1), 24 bits of mantissa (exactly representable floats).
    constexpr float uniform_float() { return static_cast<float>(next_u32() >> 8) * 0x1p-24f; }
    // Uniform in [0, 1), 53 bits.
    constexpr double uniform_double() {
        std::uint64_t hi = next_u32(), lo = next_u32();
        return static_cast<double>(((hi << 32) | lo) >> 11) * 0x1p-53;
    }
    // Uniform in [lo, hi).
    constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform_double(); }

private:
    std::uint64_t m_state = 0x853c49e6748fea9bULL;
    std::uint64_t m_inc = 0xda3e39cb94b95bdbULL;
};

}  // namespace iamatree
