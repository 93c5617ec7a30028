#pragma once
// Time Effort, Sudden vs Sustained (docs/DESCRIPTORS.md spec §3.3), T = 10 (time_effort) and T = 1
// (time_effort_1) frames at 200 Hz:
//   Tm(k) = (1/|W|) Σ_{k'∈W} Σ_i α_i ‖a_i(k')‖          [m/s²]
// W = W_T(k) clipped to the frames where acceleration is valid ([1, N-2]).
#include <vector>

#include "descriptors/finite_differences.h"
#include "descriptors/joint_set.h"
#include "descriptors/windows.h"

namespace iamatree::descriptors {

// Σ_i α_i ‖a_i(k)‖ per frame (shared by both window sizes).
void aggregated_acceleration(const Kinematics& kin, const JointSet& joints,
                             std::vector<double>& per_frame);
void time_effort(const Kinematics& kin, const std::vector<double>& per_frame, int T,
                 WindowAlign align, WindowScratch& scratch, std::vector<double>& out);

}  // namespace iamatree::descriptors
