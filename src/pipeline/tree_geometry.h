#pragma once
// FrameState -> FrameGeometry: the trunk (straight, two radii), three Hermite branches
// (p0 = trunk top, m0 = (0,0,1), p1 = tip from the lattice, m1 = (0,0,m1.z)), and the leaves
// (albedo from the tree's palette, already stored per leaf in the state).
#include <vector>

#include "scene/frame_geometry.h"
#include "sim/frame_state.h"

namespace iamatree::pipeline {

scene::FrameGeometry to_frame_geometry(const std::vector<sim::TreeInfo>& trees,
                                       const sim::FrameState& state);

}  // namespace iamatree::pipeline
