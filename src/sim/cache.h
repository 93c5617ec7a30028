#pragma once
// The simulation cache, binary format "IATCACHE" version 3 (little-endian, docs/CACHE.md): a
// header with the per-tree constants, one record per output frame (the trees' states, then the
// leaves born since the previous frame: births are stored once, never per frame), an index of
// the records and a trailer. A reader seeks: one frame costs its own record plus the births of
// the frames whose leaves may still be alive (CacheReader), whatever the animation's length.
// JSON ("iamatree-cache") lists every frame with its live leaves, for inspection only.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mapping/control_fields.h"
#include "sim/frame_record.h"
#include "sim/frame_state.h"

namespace iamatree::sim {

// 2: the header carries the animation hash. 3: leaves as births, streamed frame records,
// per-record checksums (docs/CACHE.md).
inline constexpr std::uint32_t kCacheVersion = 3;

// Bytes of the fixed-size parts (docs/CACHE.md), for the size estimate made before simulating.
// A tree state: particles, velocities, 3 splines of 4 vec3, then every control-field row (so a
// new row changes it, and the format: see docs/ARCHITECTURE.md "Add a mapped parameter").
constexpr std::uint64_t control_field_bytes() {
    std::uint64_t n = 0;
    mapping::for_each_control_field([&](mapping::Parameter p, auto) {
        n += 8 * static_cast<std::uint64_t>(mapping::parameter_components(p));
    });
    return n;
}
inline constexpr std::uint64_t kCacheTreeStateBytes =
    (5 + 5 + 3 * 4) * 24 + control_field_bytes();  // 616 with today's 9 rows
inline constexpr std::uint64_t kCacheBirthBytes = 112;
inline constexpr std::uint64_t kCacheFrameBytes = 32 + 40;  // record header + index entry
// Motion blur: one shutter instant of a record (its time, then one tree state per tree).
inline constexpr std::uint64_t kCacheShutterInstantBytes = 8;
inline constexpr std::uint64_t kCacheTreeBirthCountBytes = 4;

// Upper bound of a cache's size: header and trees (strings at most 4 kB each), frames × (record
// header + index entry + trees × (tree state + birth count)), births × birth record.
// `shutter_instants`: the motion-blur instants each record carries (0 = sharp frames).
std::uint64_t cache_size_bound(std::uint64_t trees, std::uint64_t frames, std::uint64_t births,
                               std::uint64_t shutter_instants = 0);

struct CacheHeader {
    double fps = 25.0;
    double rate_hz = 200.0;
    std::string animation_hash;  // what made it (scene_file.h animation_hash + software version)
    // The camera.shutter the records' motion-blur states were made for (0 = none; then the
    // records carry no shutter instants): a render with another shutter cannot use them.
    double shutter = 0.0;
    std::vector<TreeInfo> trees;
};

// Writes header, records (one at a time), index and trailer to `out`; records in frame order,
// each with header.trees.size() trees and births lists. Throws an input error naming `name` if
// `out` fails.
void write_cache(const CacheHeader& header, const std::vector<FrameRecord>& records,
                 std::ostream& out, const std::string& name);
// The same to `path`, atomically (temporary file + rename).
void write_cache_binary(const CacheHeader& header, const std::vector<FrameRecord>& records,
                        const std::string& path);
// Every frame with its live leaves (FrameState), for inspection; atomic.
void write_cache_json(const CacheHeader& header, const FrameSource& frames,
                      const std::string& path);

// A binary cache opened for random access. open() checks that the file is regular, its magic,
// version, trailer and the checksum of its header and index, and reads nothing else; state(n)
// reads frame n's record and the births of its live window, checking their checksums. Every
// problem is an input error naming the file (wrong magic, version 1 or 2, a JSON cache,
// truncation, a checksum mismatch, offsets out of range). Thread-safe.
class CacheReader final : public FrameSource {
public:
    static std::shared_ptr<CacheReader> open(const std::string& path);
    const CacheHeader& header() const { return m_header; }
    int frame_count() const override { return static_cast<int>(m_index.size()); }
    FrameState state(int frame) const override;
    std::uint64_t bytes_read() const;  // so far, header and index included (tests: seeking)
    ~CacheReader() override;

    struct IndexEntry {
        std::uint64_t states_offset, births_offset, births_end, states_sum, births_sum;
    };

private:
    CacheReader() = default;
    std::string read_range(std::uint64_t offset, std::uint64_t size) const;

    std::string m_path;
    std::uint64_t m_file_size = 0;
    CacheHeader m_header;
    std::vector<IndexEntry> m_index;
    struct File;
    std::unique_ptr<File> m_file;
    mutable std::mutex m_mutex;
};

// Every value finite (the cache never stores a broken state).
bool all_finite(const FrameState& f);
bool all_finite(const LeafState& l);

}  // namespace iamatree::sim
