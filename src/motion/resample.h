#pragma once
// Resampling a motion to the analysis rate (docs/DESCRIPTORS.md spec §0.1): world positions by a
// natural cubic spline in time (C2, so acceleration is continuous), so a 30 fps capture is analysed
// like a 200 Hz one.
#include "motion/motion.h"

namespace iamatree::motion {

// Resamples every point to rate_hz by a natural cubic spline in time (C2). Frame time is
// snapped to exactly 1/n when within 1e-4 relative (Bandai 0.0333333 -> 1/30), docs/DESCRIPTORS.md
// spec §0.1. Output frame j is at t = j / rate_hz, j = 0 .. floor((N-1) * dt * rate_hz) (the last
// input frame's time, never extrapolated). Points with NaN gaps: each finite run is splined on its
// own; samples inside a gap (or outside every run) stay NaN. A run of 2 frames is linear, a
// single frame is kept only where an output time falls on it. Roles, names and provenance are
// copied; fps becomes rate_hz. Throws an input error for rate_hz <= 0 or m.fps <= 0.
Motion resample(const Motion& m, double rate_hz = 200.0);
// The frame count resample(m, rate_hz) gives, without resampling (cheap: checks before work).
int resampled_frame_count(const Motion& m, double rate_hz = 200.0);

// 1/n when |frame_time_s - 1/n| <= 1e-4 * (1/n) for n = round(1/frame_time_s); else unchanged.
double snap_frame_time(double frame_time_s);

}  // namespace iamatree::motion
