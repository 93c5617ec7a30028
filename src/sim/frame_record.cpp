#include "sim/frame_record.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "sim/record_release.h"

namespace iamatree::sim {

FrameState frame_without_leaves(const FrameRecord& r) {
    FrameState f;
    f.frame = r.frame;
    f.time_s = r.time_s;
    f.step = r.step;
    f.trees = r.trees;
    f.shutter = r.shutter;
    return f;
}

void add_live_leaves(const std::vector<std::vector<LeafBirth>>& births, double dt,
                     FrameState& out) {
    if (births.size() != out.trees.size())
        throw_internal_error("a frame record has births for " + std::to_string(births.size()) +
                             " trees, the frame " + std::to_string(out.trees.size()));
    for (std::size_t t = 0; t < births.size(); ++t)
        for (const LeafBirth& b : births[t])
            if (b.birth_step <= out.step && out.step < b.death_step)
                out.trees[t].leaves.push_back(leaf_at(b, out.step, dt));
}

std::uint32_t LiveWindow::add(const FrameRecord& r) {
    std::int64_t last = std::numeric_limits<std::int64_t>::min();
    for (const auto& tree : r.births)
        for (const LeafBirth& b : tree) last = std::max(last, b.death_step);
    m_last_death.push_back(last);
    // Frames whose births are all dead now stay dead later (steps only grow): skip them.
    const auto self = static_cast<std::uint32_t>(m_last_death.size() - 1);
    while (m_first < self && m_last_death[m_first] <= r.step) ++m_first;
    return m_first;
}

MemoryFrames::MemoryFrames(std::vector<FrameRecord> records, double rate_hz)
    : m_records(std::move(records)), m_dt(1.0 / rate_hz) {}

FrameState MemoryFrames::state(int frame) const {
    return state_from_records(m_records, frame, m_dt);
}

}  // namespace iamatree::sim
