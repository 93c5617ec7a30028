#pragma once
// TreeSpec (scene file) -> the simulation's inputs and the cache's per-tree constants.
#include "scene/tree_spec.h"
#include "sim/frame_state.h"
#include "sim/tree_sim.h"

namespace iamatree::pipeline {

// Apex = position + (0, 0, trunk_height); tip_b = apex + direction_b * length_b; the ground
// (where leaves die) is the trunk base's z.
sim::TreeParams tree_params(const scene::TreeSpec& spec, int tree_index);
sim::TreeInfo tree_info(const scene::TreeSpec& spec);

}  // namespace iamatree::pipeline
