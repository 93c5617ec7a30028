#include "pipeline/tree_setup.h"

#include "core/error.h"

namespace iamatree::pipeline {

sim::TreeParams tree_params(const scene::TreeSpec& spec, int tree_index) {
    if (spec.branches.size() != static_cast<std::size_t>(sim::kBranchCount))
        throw_internal_error("tree '" + spec.name + "' has " +
                             std::to_string(spec.branches.size()) + " branches (expected 3)");
    sim::TreeParams p;
    p.name = spec.name;
    p.tree_index = tree_index;
    p.seed = spec.seed;
    p.apex = spec.position + Vec3(0.0, 0.0, spec.trunk_height);
    for (int b = 0; b < sim::kBranchCount; ++b) {
        const scene::BranchSpec& br = spec.branches[static_cast<std::size_t>(b)];
        p.tips[static_cast<std::size_t>(b)] = p.apex + glm::normalize(br.direction) * br.length;
    }
    p.leaves.rate_max = spec.leaves.rate_max;
    p.leaves.birth_radius = spec.leaves.birth_radius;
    p.leaves.size = spec.leaves.size;
    p.leaves.lifetime_s = spec.leaves.lifetime_s;
    p.leaves.ground_z = spec.position.z;
    return p;
}

sim::TreeInfo tree_info(const scene::TreeSpec& spec) {
    sim::TreeInfo t;
    t.name = spec.name;
    t.trunk_p0 = spec.position;
    t.trunk_p1 = spec.position + Vec3(0.0, 0.0, spec.trunk_height);
    t.trunk_radius_base = spec.trunk_radius_base;
    t.trunk_radius_top = spec.trunk_radius_top;
    for (std::size_t b = 0; b < spec.branches.size() && b < 3; ++b) {
        t.branch_radius_base[b] = spec.branches[b].radius_base;
        t.branch_radius_tip[b] = spec.branches[b].radius_tip;
    }
    t.bark_material = spec.bark_material;
    t.leaf_material = spec.leaf_material;
    return t;
}

}  // namespace iamatree::pipeline
