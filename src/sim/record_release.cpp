#include "sim/record_release.h"

#include <algorithm>

#include "core/error.h"

namespace iamatree::sim {

namespace {
std::size_t free_births(FrameRecord& r) {  // each tree's list emptied, the per-tree layout kept
    std::size_t n = 0;
    for (std::vector<LeafBirth>& tree : r.births) {
        n += tree.size();
        std::vector<LeafBirth>().swap(tree);
    }
    return n;
}
void free_states(FrameRecord& r) {
    std::vector<TreeState>().swap(r.trees);
    std::vector<ShutterState>().swap(r.shutter);
}
}  // namespace

RecordRelease::RecordRelease(int first_read_frame, int last_read_frame)
    : m_first(static_cast<std::size_t>(std::max(first_read_frame, 0))),
      m_last(static_cast<std::size_t>(std::max(last_read_frame, first_read_frame))),
      m_tail_done(m_last + 1) {}

void RecordRelease::after_frame(std::vector<FrameRecord>& records) {
    if (records.empty()) return;
    const std::size_t f = records.size() - 1;
    // Tree and shutter states: only frame n's own reader needs them.
    for (; m_states_done < std::min(f + 1, m_first); ++m_states_done)
        free_states(records[m_states_done]);
    if (f > m_last) free_states(records[f]);
    // Births before the read frames: dead for every frame from min(f, first read) on.
    const std::size_t dead_before = records[std::min(f, m_first)].first_live_frame;
    for (; m_births_done < dead_before; ++m_births_done)
        m_births_freed += free_births(records[m_births_done]);
    // Births after the read frames: only the readers during the simulation, until they die.
    for (; m_tail_done < records[f].first_live_frame; ++m_tail_done)
        m_births_freed += free_births(records[m_tail_done]);
}

FrameState state_from_records(const std::vector<FrameRecord>& records, int frame, double dt) {
    if (frame < 0 || static_cast<std::size_t>(frame) >= records.size())
        throw_internal_error("frame " + std::to_string(frame) + " outside the records");
    const FrameRecord& r = records[static_cast<std::size_t>(frame)];
    FrameState out = frame_without_leaves(r);
    for (auto g = static_cast<std::size_t>(r.first_live_frame);
         g <= static_cast<std::size_t>(frame); ++g)
        add_live_leaves(records[g].births, dt, out);
    return out;
}

}  // namespace iamatree::sim
