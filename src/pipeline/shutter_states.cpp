#include "pipeline/shutter_states.h"

#include <cmath>

#include "core/error.h"

namespace iamatree::pipeline {

std::vector<double> shutter_instants(std::int64_t frame_step, double rate_hz, double fps,
                                     double shutter, int count) {
    if (!(shutter > 0.0 && shutter <= 1.0) || count < 2)
        throw_internal_error("shutter instants need a shutter in (0, 1] and 2 or more instants");
    const double half = 0.5 * shutter * rate_hz / fps;  // in steps
    const double centre = static_cast<double>(frame_step);
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const double u = static_cast<double>(i) / static_cast<double>(count - 1);
        out.push_back(2 * i == count - 1 ? centre : centre - half + 2.0 * half * u);
    }
    return out;
}

sim::TreeState blend(const sim::TreeState& a, const sim::TreeState& b, double t) {
    sim::TreeState s;
    for (std::size_t p = 0; p < a.particles.size(); ++p) {
        s.particles[p] = a.particles[p] + (b.particles[p] - a.particles[p]) * t;
        s.velocities[p] = a.velocities[p] + (b.velocities[p] - a.velocities[p]) * t;
    }
    for (std::size_t i = 0; i < a.splines.size(); ++i) {
        const sim::SplineState &x = a.splines[i], &y = b.splines[i];
        s.splines[i] = {x.p0 + (y.p0 - x.p0) * t, x.m0 + (y.m0 - x.m0) * t,
                        x.p1 + (y.p1 - x.p1) * t, x.m1 + (y.m1 - x.m1) * t};
    }
    s.controls = mapping::lerp(a.controls, b.controls, t);
    return s;
}

const sim::TreeState& ShutterSampler::at_step(std::int64_t k) {
    for (const Memo& m : m_memo)
        if (m.step == k) return m.state;
    if (k < m_sim.step_index())
        throw_internal_error("motion blur: shutter instant at step " + std::to_string(k) +
                             " is behind the simulation (step " +
                             std::to_string(m_sim.step_index()) + ")");
    while (m_sim.step_index() < k) m_sim.step();
    Memo& slot = m_memo[m_next];
    m_next = 1 - m_next;
    slot.step = k;
    slot.state = m_sim.state(false);
    return slot.state;
}

sim::TreeState ShutterSampler::at(double step) {
    // Before step 0 (the first frame's shutter opens before the performance starts), the tree
    // holds its first state.
    const double s = std::max(step, 0.0);
    const std::int64_t k0 = static_cast<std::int64_t>(std::floor(s));
    const double t = s - static_cast<double>(k0);
    if (t <= 0.0) return at_step(k0);
    const sim::TreeState a = at_step(k0);  // a copy: the next call may reuse its slot
    return blend(a, at_step(k0 + 1), t);
}

}  // namespace iamatree::pipeline
