#pragma once
// Motion blur from the simulation: the trees' states at equally spaced instants over a frame's
// shutter. The simulation steps at a fixed rate (200 Hz for the captures: 8 steps per 25 fps
// frame, 4 inside a 180° shutter), so the states exist; an instant between two steps is the
// linear blend of the two step states (particles, velocities, splines), which makes the
// shutter exact for any fps and shutter fraction without changing the simulation itself.
#include <cstdint>
#include <vector>

#include "sim/frame_state.h"
#include "sim/tree_sim.h"

namespace iamatree::pipeline {

// Instants per shutter: open, middle (= the frame's own state), close. Embree interpolates the
// curves linearly between them; three keep a branch tip's arc within a 180° shutter.
inline constexpr int kShutterTimeSteps = 3;

// The instants of a frame's shutter, in (fractional) simulation steps: the frame's step ±
// shutter × rate / fps / 2, `count` of them equally spaced from open to close. shutter in (0, 1].
std::vector<double> shutter_instants(std::int64_t frame_step, double rate_hz, double fps,
                                     double shutter, int count = kShutterTimeSteps);

// Samples one TreeSim at increasing instants (the simulation only steps forward). Remembers the
// last two step states, so consecutive shutters may share a step (shutter = 1) and an instant
// may fall one step behind the simulation. An instant further behind is an internal error.
class ShutterSampler {
public:
    explicit ShutterSampler(sim::TreeSim& sim) : m_sim(sim) {}
    // The tree at `step` (fractional: a blend of floor and ceil), without leaves. Steps the
    // simulation forward as needed (may throw its stability error).
    sim::TreeState at(double step);

private:
    const sim::TreeState& at_step(std::int64_t k);

    sim::TreeSim& m_sim;
    struct Memo {
        std::int64_t step = -1;
        sim::TreeState state;
    };
    Memo m_memo[2];
    int m_next = 0;  // which memo slot is overwritten next
};

// The linear blend a + (b - a) t of two states of one tree (no leaves; controls blended too).
sim::TreeState blend(const sim::TreeState& a, const sim::TreeState& b, double t);

}  // namespace iamatree::pipeline
