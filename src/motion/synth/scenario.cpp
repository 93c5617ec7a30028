#include "motion/synth/scenario.h"

#include <algorithm>
#include <cmath>

namespace iamatree::motion::synth {

std::string_view phase_name(Phase p) {
    switch (p) {
        case Phase::IntroBow:
            return "introduction bow";
        case Phase::Incantations:
            return "incantations";
        case Phase::Grab:
            return "grabbing the box";
        case Phase::Show:
            return "showing the result";
        case Phase::FinalBow:
            return "final bow";
        case Phase::Count:
            break;
    }
    return "?";
}

double Timeline::progress(Phase p, double t) const {
    const double a = start(p), b = end(p);
    return std::clamp((t - a) / (b - a), 0.0, 1.0);
}

double Timeline::weight(Phase p, double t) const {
    // step_i(t) rises from 0 to 1 across inner boundary i; w_p = step_p − step_{p+1}.
    auto step = [&](int i) {
        if (i <= 0) return 1.0;
        if (i >= kPhaseCount) return 0.0;
        return smootherstep((t - boundary[i]) / blend_s + 0.5);
    };
    const int i = static_cast<int>(p);
    return step(i) - step(i + 1);
}

Timeline make_timeline(double duration_s, Rng& rng) {
    constexpr std::array<double, kPhaseCount> kShare{0.17, 0.28, 0.20, 0.18, 0.17};
    std::array<double, kPhaseCount> share{};
    double sum = 0.0;
    for (int p = 0; p < kPhaseCount; ++p) {
        share[p] = kShare[p] + rng.uniform(-0.015, 0.015);
        sum += share[p];
    }
    Timeline tl;
    tl.duration_s = duration_s;
    tl.boundary[0] = 0.0;
    for (int p = 0; p < kPhaseCount; ++p)
        tl.boundary[p + 1] = tl.boundary[p] + duration_s * share[p] / sum;
    tl.boundary[kPhaseCount] = duration_s;
    // Cross-fade: 0.8 s, but never more than a third of the shortest phase.
    double shortest = duration_s;
    for (int p = 0; p < kPhaseCount; ++p)
        shortest = std::min(shortest, tl.boundary[p + 1] - tl.boundary[p]);
    tl.blend_s = std::min(0.8, shortest / 3.0);
    return tl;
}

double smootherstep(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (u * (u * 6.0 - 15.0) + 10.0);
}

double ease(double u, double sharpness) {
    u = std::clamp(u, 0.0, 1.0);
    const double w = 1.0 - u;
    const double g = (1.0 - sharpness) * u + sharpness * (1.0 - w * w * w);
    return smootherstep(g);
}

double smooth_bump(double s) {
    if (s <= 0.0 || s >= 1.0) return 0.0;
    const double q = s * (1.0 - s);
    return 64.0 * q * q * q;
}

double key_track(double u, std::span<const Key> keys, double transition_fraction,
                 double sharpness) {
    if (keys.empty()) return 0.0;
    if (u <= keys.front().u) return keys.front().value;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
        const Key& a = keys[k];
        const Key& b = keys[k + 1];
        if (u < b.u) {
            const double s = (u - a.u) / (b.u - a.u) / transition_fraction;
            return a.value + (b.value - a.value) * ease(s, sharpness);
        }
    }
    return keys.back().value;
}

}  // namespace iamatree::motion::synth
