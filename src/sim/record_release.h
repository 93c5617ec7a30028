#pragma once
// Frees the frame records a reader will never need while a simulation goes on
// (pipeline::AnimationOptions::first_read_frame / last_read_frame). A render of the frames
// [F, L] reads frame n's tree states and the births of the frames [first_live_frame(n), n]
// (sim/frame_record.h); a reader during the simulation (framing over the animation) reads each
// frame just after it is made. So once the simulation is past frame f, the tree and shutter
// states of every g outside [F, L] and the births of every g < first_live_frame(f) outside
// [first_live_frame(F), L] are dead weight. Freeing them keeps the in-process animation at the
// live leaves' births plus the frames read, whatever the frame index (before: every birth and
// every frame's tree and shutter states since frame 0). No value changes: what is kept is
// exactly what the readers read.
#include <cstddef>
#include <vector>

#include "sim/frame_record.h"

namespace iamatree::sim {

class RecordRelease {
public:
    // Frames outside [first_read_frame, last_read_frame] are never read through state().
    RecordRelease(int first_read_frame, int last_read_frame);
    // Called after records.back() (frame records.size() - 1) is made and read by whoever reads
    // it during the simulation.
    void after_frame(std::vector<FrameRecord>& records);
    std::size_t births_released() const { return m_births_freed; }  // leaf births freed so far

private:
    std::size_t m_first, m_last;
    std::size_t m_states_done = 0, m_births_done = 0;  // records [0, done) already freed
    std::size_t m_tail_done;                           // and records (m_last, m_tail_done)
    std::size_t m_births_freed = 0;
};

// The state of `frame` from records [0, frame] (leaves rebuilt: MemoryFrames::state).
FrameState state_from_records(const std::vector<FrameRecord>& records, int frame, double dt);

}  // namespace iamatree::sim
