#pragma once
// Weight Effort, Strong vs Light (docs/DESCRIPTORS.md spec §3.5), T = 20 frames at 200 Hz:
//   E(k') = Σ_i α_i ‖v_i(k')‖² ;  Wt(k) = max_{k'∈W} E(k')      [m²/s²]
// (2× the kinetic energy per kg with mass weights.) W = W_T(k) clipped to [1, N-2].
#include <vector>

#include "descriptors/finite_differences.h"
#include "descriptors/joint_set.h"
#include "descriptors/windows.h"

namespace iamatree::descriptors {

void weight_effort(const Kinematics& kin, const JointSet& joints, int T, WindowAlign align,
                   std::vector<double>& per_frame, std::vector<double>& out);

}  // namespace iamatree::descriptors
