#pragma once
// The simulation cache: every output frame's FrameState plus the per-tree constants, so a render
// node builds any frame's geometry without re-simulating. Binary format "IATCACHE" version 1
// (little-endian, docs/CACHE.md): header, trees, a frame offset index, frames, checksum trailer.
// JSON ("iamatree-cache") carries the same fields, for inspection.
#include <string>
#include <vector>

#include "sim/frame_state.h"

namespace iamatree::sim {

// 2: the header carries the animation hash (docs/CACHE.md).
inline constexpr std::uint32_t kCacheVersion = 2;

struct CacheData {
    double fps = 25.0;
    double rate_hz = 200.0;
    std::string animation_hash;  // what made it (scene_file.h animation_hash + software version)
    std::vector<TreeInfo> trees;
    std::vector<FrameState> frames;
};

std::string encode_cache(const CacheData& data);  // the binary bytes
// Errors (input, naming `name`) for a wrong magic/version, truncation or a bad checksum.
CacheData decode_cache(const std::string& bytes, const std::string& name);

void write_cache_binary(const CacheData& data, const std::string& path);  // atomic
void write_cache_json(const CacheData& data, const std::string& path);    // atomic
CacheData read_cache(const std::string& path);

// Every value finite (the cache never stores a broken state).
bool all_finite(const FrameState& f);

}  // namespace iamatree::sim
