#pragma once
// Shape Directional, arc-like vs spoke-like (docs/DESCRIPTORS.md spec §3.1): speed-weighted
// curvature of the hand paths on non-overlapping blocks of B = 10 frames (at 200 Hz), interpolated
// per frame.
//   κ_i(k)  = ‖v_i(k) × a_i(k)‖ / ‖v_i(k)‖³                                   [1/m]
//   SD(b)   = Σ_i α_i · Σ_{k∈B_b} ‖v_i × a_i‖ / Σ_{k∈B_b} ‖v_i‖³               (ratio of sums)
// B_b = {bB, …, bB+B−1} (the last block may be shorter); SD(b) is placed at the block centre
// bB + (|B_b|−1)/2 and linearly interpolated per frame (held constant before the first and after
// the last centre). A joint whose block has Σ‖v‖³ < (0.05 m/s)³·|B_b| (near stop: κ is noise)
// reuses its previous block's ratio (the first such blocks take the first valid ratio; a joint
// that never moves gives 0). A block touching NaN is NaN.
#include <vector>

#include "descriptors/finite_differences.h"
#include "descriptors/joint_set.h"

namespace iamatree::descriptors {

inline constexpr double kShapeMinSpeed_mps = 0.05;

struct ShapeScratch {
    std::vector<double> ratio;   // per block and joint
    std::vector<double> block;   // per block: SD(b)
    std::vector<double> centre;  // per block: centre frame
};
void shape_directional(const Kinematics& kin, const JointSet& joints, int block_frames,
                       ShapeScratch& scratch, std::vector<double>& out);

}  // namespace iamatree::descriptors
