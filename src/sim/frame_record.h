#pragma once
// The compact animation (docs/CACHE.md, version 3). Leaves move at constant velocity once
// emitted, so a leaf is its birth (sim/leaves.h LeafBirth); an output frame is recorded as the
// trees' states without leaves plus the leaves born since the previous frame. A frame's live
// leaves are rebuilt from the births of the frames [first_live_frame, frame] with leaf_at, the
// function the simulation's own snapshot uses: the same LeafState values, bit for bit. Memory and
// cache size grow with births (rate × duration), not with live leaves × frames.
#include <cstdint>
#include <vector>

#include "sim/frame_state.h"
#include "sim/leaves.h"

namespace iamatree::sim {

struct FrameRecord {
    int frame = 0;
    double time_s = 0.0;
    std::int64_t step = 0;
    // Every birth recorded in frames before this one is dead at `step`: a reader of this frame
    // needs the births of the frames [first_live_frame, frame] only (at most the longest
    // lifetime back, whatever the animation's length).
    std::uint32_t first_live_frame = 0;
    std::vector<TreeState> trees;  // in scene order, leaves empty
    // Per tree, in birth order: the leaves born in (previous frame's step, step], albedo filled.
    std::vector<std::vector<LeafBirth>> births;
    // Motion blur: the trees inside the shutter (FrameState::shutter); in memory only, the cache
    // does not store them (render --cache with a shutter re-simulates).
    std::vector<ShutterState> shutter;
};

// The record's frame, step and trees (no leaves).
FrameState frame_without_leaves(const FrameRecord& r);

// Appends to out.trees[t].leaves the leaves of births[t] alive at out.step, in birth order.
// Called for the records [first_live_frame, frame] in order, it gives the simulation's list.
void add_live_leaves(const std::vector<std::vector<LeafBirth>>& births, double dt, FrameState& out);

// Works out first_live_frame while records are made in frame order.
class LiveWindow {
public:
    // The first_live_frame of `r`, the next frame (its births included).
    std::uint32_t add(const FrameRecord& r);

private:
    std::vector<std::int64_t> m_last_death;  // per frame: the latest death step of its births
    std::uint32_t m_first = 0;
};

// An animation's frames on demand: in memory (MemoryFrames) or read from a cache file
// (sim/cache.h CacheReader).
class FrameSource {
public:
    virtual ~FrameSource() = default;
    virtual int frame_count() const = 0;
    virtual FrameState state(int frame) const = 0;  // frame in [0, frame_count), leaves rebuilt
};

class MemoryFrames final : public FrameSource {
public:
    MemoryFrames(std::vector<FrameRecord> records, double rate_hz);
    int frame_count() const override { return static_cast<int>(m_records.size()); }
    FrameState state(int frame) const override;
    const std::vector<FrameRecord>& records() const { return m_records; }

private:
    std::vector<FrameRecord> m_records;
    double m_dt;
};

}  // namespace iamatree::sim
