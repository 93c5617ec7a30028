#pragma once
// Space Effort, Direct vs Indirect (docs/DESCRIPTORS.md spec §3.4), T = 10 frames at 200 Hz:
//   L_i(k) = Σ_{k'=k0+1}^{k1} ‖x_i(k') − x_i(k'−1)‖   (path length over the window [k0, k1])
//   D_i(k) = ‖x_i(k1) − x_i(k0)‖                        (net displacement)
//   S(k)   = Σ_i α_i (L_i + ε) / (D_i + ε)              dimensionless, ≥ 1; ε = 1e-4 m
// The window is W_T(k) over positions (valid on every frame), so S(0) = 1 for a trailing window.
#include <vector>

#include "descriptors/finite_differences.h"
#include "descriptors/joint_set.h"
#include "descriptors/windows.h"

namespace iamatree::descriptors {

inline constexpr double kSpaceEpsilon_m = 1e-4;

struct SpaceScratch {
    std::vector<double> cumulative;  // per frame and joint of the set: path length from frame 0
    std::vector<int> nan_prefix;     // frames (before k) where a joint of the set is NaN
};
void space_effort(const SeriesView& x, const JointSet& joints, int T, WindowAlign align,
                  SpaceScratch& scratch, std::vector<double>& out);

}  // namespace iamatree::descriptors
