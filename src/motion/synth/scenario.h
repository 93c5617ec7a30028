#pragma once
// "The Disappearing Box" (the mime scenario of the paper): introduction bow, incantations over
// an imaginary box, grabbing the box (it vanishes between the hands), showing the result (arms
// open), final bow. Phase boundaries scale with the requested duration; smooth easing helpers.
#include <array>
#include <span>
#include <string_view>

#include "core/rng.h"

namespace iamatree::motion::synth {

enum class Phase : int { IntroBow, Incantations, Grab, Show, FinalBow, Count };
inline constexpr int kPhaseCount = static_cast<int>(Phase::Count);
std::string_view phase_name(Phase p);

struct Timeline {
    double duration_s = 0.0;
    std::array<double, kPhaseCount + 1> boundary{};  // phase p spans [boundary[p], boundary[p+1])
    double blend_s = 0.0;                            // cross-fade width at each inner boundary

    double start(Phase p) const { return boundary[static_cast<int>(p)]; }
    double end(Phase p) const { return boundary[static_cast<int>(p) + 1]; }
    // Progress through phase p in [0, 1] (clamped outside the phase).
    double progress(Phase p, double t) const;
    // Smooth partition of unity over the phases (C2 cross-fades of width blend_s).
    double weight(Phase p, double t) const;
};

// Nominal shares 17/28/20/18/17 % of the duration, each jittered by the seed's rng (± 1.5 %).
Timeline make_timeline(double duration_s, Rng& rng);

// 6u⁵ − 15u⁴ + 10u³ on [0, 1] (clamped): zero first and second derivative at both ends, so any
// chain of eased segments is C2.
double smootherstep(double u);
// smootherstep(g(u)) with g = (1 − k)·u + k·(1 − (1 − u)³): k = 0 symmetric, k = 1 abrupt onset
// and slow settling (the "sudden" quality). Still C2 at the ends.
double ease(double u, double sharpness);
// C2 bump on [0, 1]: 64·(s(1 − s))³, peak 1 at s = 1/2, zero outside.
double smooth_bump(double s);

struct Key {
    double u;  // phase progress, increasing
    double value;
};
// Piecewise eased interpolation through keys; within each segment the change happens in the
// first `transition_fraction` of it and is then held (quick performers arrive early).
double key_track(double u, std::span<const Key> keys, double transition_fraction, double sharpness);

}  // namespace iamatree::motion::synth
