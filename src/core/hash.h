#pragma once
// FNV-1a, 64 bit (Fowler, Noll, Vo): h = (h ^ byte) * 0x100000001b3, starting from the offset
// basis 0xcbf29ce484222325. Used for the scene hash and the cache checksum: cheap, stable
// across machines and releases, and enough to detect a changed or torn file (not a
// cryptographic hash).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace iamatree {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 0xcbf29ce484222325ULL;
inline constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ULL;

// Continues hash `h` over `bytes` (pass kFnv1aOffsetBasis to start).
constexpr std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = kFnv1aOffsetBasis) {
    for (unsigned char c : bytes) h = (h ^ c) * kFnv1aPrime;
    return h;
}

// 16 lower-case hex digits.
std::string hex16(std::uint64_t h);

}  // namespace iamatree
