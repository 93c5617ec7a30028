#pragma once
// Optional zero-phase low-pass on positions before differentiating (docs/DESCRIPTORS.md spec §0.2;
// off by default): 4th-order Butterworth as two biquads (bilinear transform with pre-warping, Q =
// 1/(2cos(π/8)) and 1/(2cos(3π/8))), run forward then backward (filtfilt: the magnitude response
// is squared, the phase is zero). Each end is extended by odd reflection (3·rate/fc samples,
// at most N−1) and the filter state starts at the steady state of the first sample.
// NaN gaps: every finite run between gaps is filtered on its own.
#include <vector>

#include "core/math.h"

namespace iamatree::descriptors {

// Filters frame-major positions in place. Throws an input error unless 0 < cutoff < rate/2.
void lowpass_positions(std::vector<Vec3>& positions, int frames, int points, double rate_hz,
                       double cutoff_hz);

}  // namespace iamatree::descriptors
