#pragma once
// Flow Effort, Free vs Bound (docs/DESCRIPTORS.md spec §3.2), T = 20 frames at 200 Hz:
//   F(k) = (1/|W|) Σ_{k'∈W} Σ_i α_i ‖j_i(k')‖            [m/s³]
// W = W_T(k) clipped to the frames where jerk is valid ([2, N-3]).
#include <vector>

#include "descriptors/finite_differences.h"
#include "descriptors/joint_set.h"
#include "descriptors/windows.h"

namespace iamatree::descriptors {

// per_frame is scratch (Σ α‖j‖ per frame), kept by the caller to avoid reallocation.
void flow_effort(const Kinematics& kin, const JointSet& joints, int T, WindowAlign align,
                 std::vector<double>& per_frame, WindowScratch& scratch, std::vector<double>& out);

}  // namespace iamatree::descriptors
