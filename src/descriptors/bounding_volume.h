#pragma once
// Bounding Volume (docs/DESCRIPTORS.md spec §2): volume of the world-axis-aligned box of the
// joints,
//   BV(k) = (max_i x_i,x − min_i x_i,x)·(max_i x_i,y − min_i x_i,y)·(max_i x_i,z − min_i x_i,z)
//   [m³]
// per frame (T = 1), over the skeleton joints (End Sites excluded so files with and without
// real End Sites compare). NaN if any joint is NaN at that frame.
#include <vector>

#include "descriptors/finite_differences.h"
#include "descriptors/joint_set.h"

namespace iamatree::descriptors {

void bounding_volume(const SeriesView& x, const JointSet& joints, std::vector<double>& out);

}  // namespace iamatree::descriptors
