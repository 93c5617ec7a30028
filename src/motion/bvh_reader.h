#pragma once
// BVH (Biovision hierarchy) text parser: HIERARCHY (ROOT/JOINT/End Site, OFFSET, CHANNELS with
// any subset and order of the six channels) and MOTION (Frames:, Frame Time:, one line of
// channel values per frame). Hand-written tokenizer with std::from_chars; no recursion (depth
// is limited), memory grows with the data actually read (never from the `Frames:` header).
// Every problem is an input error "FILE:LINE: ..." (docs/MOTION.md lists the grammar).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace iamatree::motion {

enum class BvhChannel : std::uint8_t {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation
};

struct BvhJoint {
    std::string name;                  // End Sites are named "<parent>_end"
    int parent = -1;                   // index into BvhFile::joints; -1 for a ROOT
    Vec3 offset{0.0};                  // OFFSET, file units, file axes
    std::vector<BvhChannel> channels;  // in file order (rotation order = this order)
    int first_channel = 0;             // index of channels[0] within a frame's values
    bool end_site = false;
    int line = 0;  // line of the ROOT/JOINT/End Site keyword
};

struct BvhFile {
    std::string source;            // file name used in messages
    std::vector<BvhJoint> joints;  // depth-first file order: parents before children
    int channel_count = 0;         // values per frame
    int frame_count = 0;
    double frame_time_s = 0.0;   // as written (not snapped)
    std::vector<double> values;  // frame-major, frame_count * channel_count
    double value(int frame, int channel) const {
        return values[static_cast<std::size_t>(frame) * channel_count + channel];
    }
};

// Limits that keep malformed input cheap (exceeding one is an input error).
inline constexpr int kBvhMaxDepth = 256;
inline constexpr int kBvhMaxJoints = 10000;
inline constexpr std::size_t kBvhMaxFileBytes = std::size_t{256} << 20;  // 256 MiB

// Parses BVH text; `name` is the file name used in error messages.
BvhFile parse_bvh(std::string_view text, std::string name);
// Reads and parses a file (refuses files above kBvhMaxFileBytes).
BvhFile read_bvh_file(const std::string& path);

}  // namespace iamatree::motion
