#pragma once
// Motion -> descriptor table: resample to the analysis rate (natural cubic spline,
// motion::resample), optional zero-phase low-pass, finite differences once, then every descriptor
// of descriptor_names() (docs/DESCRIPTORS.md, "The specification").
#include <map>
#include <span>
#include <string>

#include "core/enum_names.h"
#include "descriptors/analysis_limits.h"
#include "descriptors/descriptor_table.h"
#include "descriptors/windows.h"
#include "motion/motion.h"

namespace iamatree::descriptors {

// Per-joint weights of the Effort sums: uniform, or de Leva segment masses
// (motion::point_mass_weights), renormalised.
enum class JointWeights { Uniform, Mass };
inline constexpr EnumName<JointWeights> kJointWeightsNames[] = {{JointWeights::Uniform, "uniform"},
                                                                {JointWeights::Mass, "mass"}};
constexpr std::span<const EnumName<JointWeights>> enum_names(JointWeights) {
    return kJointWeightsNames;
}

// What a NaN gap among the points the descriptors read does: an error, or NaN rows.
enum class GapPolicy { Fail, Skip };
inline constexpr EnumName<GapPolicy> kGapPolicyNames[] = {{GapPolicy::Fail, "fail"},
                                                          {GapPolicy::Skip, "skip"}};
constexpr std::span<const EnumName<GapPolicy>> enum_names(GapPolicy) { return kGapPolicyNames; }

// The centre of mass: the de Leva body model, which needs the body roles (a motion without them
// is an input error naming the missing roles), or — chosen explicitly, for marker sets that do
// not cover the body — the mean of the skeleton joints / markers, a partial model.
enum class ComModel { Body, MarkersMean };
inline constexpr EnumName<ComModel> kComModelNames[] = {{ComModel::Body, "body"},
                                                        {ComModel::MarkersMean, "markers-mean"}};
constexpr std::span<const EnumName<ComModel>> enum_names(ComModel) { return kComModelNames; }

struct AnalysisOptions {
    double rate_hz = 200.0;
    JointWeights weights = JointWeights::Uniform;
    WindowAlign window = WindowAlign::Trailing;
    // Windows in seconds = the paper's 20/10/10/20/10 frames at 200 Hz.
    double flow_window_s = 0.1, time_window_s = 0.05, space_window_s = 0.05, weight_window_s = 0.1,
           shape_block_s = 0.05;
    bool lowpass = false;
    double lowpass_hz = 10.0;          // 4th-order Butterworth, forward-backward (zero phase)
    GapPolicy gaps = GapPolicy::Fail;  // skip: NaN rows for frames touching a gap
    ComModel com = ComModel::Body;
    double max_duration_s = kDefaultMaxDurationS;  // longer: refused up front (analysis_limits.h)
};

// Throws an input error (naming the motion's source) for bad options, motions without the roles
// needed, or gaps under GapPolicy::Fail.
DescriptorTable analyze_motion(const motion::Motion& motion, const AnalysisOptions& options = {});

// The window (frames at options.rate_hz) each windowed column of analyze_motion is computed
// with; columns not listed are per-frame (window 1). Stored in DescriptorTable::window_frames.
std::map<std::string, int> column_windows(const AnalysisOptions& options);

// Window length in frames at `rate_hz` for a window of `seconds` (at least 1): round(seconds*rate).
int window_frames(double seconds, double rate_hz);

}  // namespace iamatree::descriptors
