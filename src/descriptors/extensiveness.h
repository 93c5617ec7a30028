#pragma once
// Extensiveness (docs/DESCRIPTORS.md spec §3.6): mean distance of the 7 end effectors to the CoM,
//   E = {LeftHand, RightHand, LeftFoot(ankle), RightFoot, LeftShoulder(glenohumeral),
//        RightShoulder, Head}
//   Ext(k) = (1/|E|) Σ_{e∈E} ‖x_e(k) − CoM(k)‖          [m], per frame (T = 1).
#include <vector>

#include "core/math.h"
#include "descriptors/finite_differences.h"

namespace iamatree::descriptors {

void extensiveness(const SeriesView& x, const std::vector<Vec3>& com,
                   const std::vector<int>& effectors, std::vector<double>& out);

}  // namespace iamatree::descriptors
