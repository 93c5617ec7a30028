#pragma once
// Root→CoM offset with the heading removed (docs/DESCRIPTORS.md spec §1, [PROPOSAL] vector form):
//   d(k) = R_yaw(k)ᵀ · (CoM(k) − x_root(k))
// R_yaw is the rotation about the up axis (Z) taking world +X to the horizontal hip line
// h = x_leftHip − x_rightHip (the Motion model has no joint rotations, so the heading comes from
// the hips). Body axes of d: x towards the left hip, z up, y = z × x (backward). With no hip
// roles the world axes are kept (yaw = 0). No d_ref is subtracted here (the mapping may).
#include <vector>

#include "core/math.h"
#include "descriptors/finite_differences.h"

namespace iamatree::descriptors {

// `com` has one entry per frame; root/left_hip/right_hip are point indices (hips may be -1).
void com_offset(const SeriesView& x, const std::vector<Vec3>& com, int root, int left_hip,
                int right_hip, std::vector<Vec3>& out);

}  // namespace iamatree::descriptors
