#pragma once
// Motion -> descriptor table: resample to the analysis rate (natural cubic spline,
// motion::resample), optional zero-phase low-pass, finite differences once, then every descriptor
// of descriptor_names() (docs/DESCRIPTORS.md; spec ../shared/design/descriptors.md).
#include <string>

#include "descriptors/descriptor_table.h"
#include "motion/motion.h"

namespace iamatree::descriptors {

struct AnalysisOptions {
    double rate_hz = 200.0;
    std::string weights = "uniform";  // or "mass" (motion::point_mass_weights), renormalised
    std::string window = "trailing";  // or "centred"
    // Windows in seconds = the paper's 20/10/10/20/10 frames at 200 Hz.
    double flow_window_s = 0.1, time_window_s = 0.05, space_window_s = 0.05, weight_window_s = 0.1,
           shape_block_s = 0.05;
    bool lowpass = false;
    double lowpass_hz = 10.0;   // 4th-order Butterworth, forward-backward (zero phase)
    std::string gaps = "fail";  // "fail" or "skip" (NaN rows for frames touching a gap)
};

// Throws an input error (naming the motion's source) for bad options, motions without the roles
// needed, or gaps under gaps = "fail".
DescriptorTable analyze_motion(const motion::Motion& motion, const AnalysisOptions& options = {});

// Window length in frames at `rate_hz` for a window of `seconds` (at least 1): round(seconds*rate).
int window_frames(double seconds, double rate_hz);

}  // namespace iamatree::descriptors
