#pragma once
// Cost checked before the work starts: a motion's duration, which the analysis turns into
// duration × rate frames (resampling, four derivatives, every descriptor column). A 13 kB BVH
// with `Frame Time: 60` lasts hours; at 200 Hz that is millions of frames and gigabytes, so it
// is refused at once instead of after minutes of resampling.
#include "motion/motion.h"

namespace iamatree::descriptors {

// The default of AnalysisOptions::max_duration_s (and of `--max-duration`): one hour, 720 000
// frames at 200 Hz (a few hundred MB of analysis), longer than any take we know of.
inline constexpr double kDefaultMaxDurationS = 3600.0;

// Throws an input error naming the motion's file, its duration (frames × frame time), the
// analysis frames it would make and the option that raises the limit, when the motion lasts
// longer than max_duration_s. Computed from the header values only (before resampling).
void check_duration_limit(const motion::Motion& m, double rate_hz, double max_duration_s);

}  // namespace iamatree::descriptors
