#pragma once
// Gap policy for marker trajectories: invalid samples are NaN; gaps (runs of NaN frames with a
// valid sample on both sides) up to a maximum length are filled by cubic Hermite
// interpolation; longer gaps and gaps at the start or end stay NaN and are reported.
#include <vector>

#include "core/math.h"

namespace iamatree::motion {

struct GapStats {
    int point = -1;
    int count = 0;           // number of NaN runs
    int longest_frames = 0;  // longest run
    int missing_frames = 0;  // total NaN frames
};

// Fills interior gaps of at most `max_gap_frames` frames in every point of the frame-major
// array `positions` (frames x points). Returns the number of frames filled.
int fill_gaps(std::vector<Vec3>& positions, int frames, int points, int max_gap_frames);

// Gaps per point (only points with at least one NaN frame), in point order.
std::vector<GapStats> gap_stats(const std::vector<Vec3>& positions, int frames, int points);

}  // namespace iamatree::motion
