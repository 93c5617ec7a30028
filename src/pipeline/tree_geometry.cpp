#include "pipeline/tree_geometry.h"

#include "core/error.h"

namespace iamatree::pipeline {

namespace {
// The trunk (constant) and the three Hermite branches of one tree state.
scene::TreeGeometry tree_geometry(const sim::TreeInfo& info, const sim::TreeState& ts) {
    scene::TreeGeometry tg;
    tg.trunk.p0 = Vec3f(info.trunk_p0);
    tg.trunk.p1 = Vec3f(info.trunk_p1);
    tg.trunk.r0 = static_cast<float>(info.trunk_radius_base);
    tg.trunk.r1 = static_cast<float>(info.trunk_radius_top);
    for (int b = 0; b < sim::kBranchCount; ++b) {
        const sim::SplineState& s = ts.splines[static_cast<std::size_t>(b)];
        scene::BranchGeometry bg;
        bg.p0 = Vec3f(s.p0);
        bg.m0 = Vec3f(s.m0);
        bg.p1 = Vec3f(s.p1);
        bg.m1 = Vec3f(s.m1);
        bg.r0 = static_cast<float>(info.branch_radius_base[static_cast<std::size_t>(b)]);
        bg.r1 = static_cast<float>(info.branch_radius_tip[static_cast<std::size_t>(b)]);
        tg.branches.push_back(bg);
    }
    return tg;
}
}  // namespace

scene::FrameGeometry to_frame_geometry(const std::vector<sim::TreeInfo>& trees,
                                       const sim::FrameState& state) {
    if (state.trees.size() != trees.size())
        throw_internal_error("frame state has " + std::to_string(state.trees.size()) +
                             " trees, expected " + std::to_string(trees.size()));
    scene::FrameGeometry g;
    g.frame = state.frame;
    g.time_s = state.time_s;
    std::size_t leaf_count = 0;
    for (const auto& t : state.trees) leaf_count += t.leaves.size();
    g.leaves.reserve(leaf_count);
    for (std::size_t i = 0; i < trees.size(); ++i) {
        const sim::TreeState& ts = state.trees[i];
        g.trees.push_back(tree_geometry(trees[i], ts));
        for (const sim::LeafState& l : ts.leaves) {
            scene::LeafGeometry lg;
            lg.id = l.id;
            lg.tree = static_cast<int>(i);
            lg.position = Vec3f(l.position);
            lg.velocity = Vec3f(l.velocity);
            lg.size = static_cast<float>(l.size);
            lg.albedo = l.albedo;
            g.leaves.push_back(lg);
        }
    }
    // Motion blur: the shutter's instants, each a full set of trees.
    if (state.shutter.size() >= 2) {
        g.shutter_open_s = state.shutter.front().time_s;
        g.shutter_close_s = state.shutter.back().time_s;
        for (const sim::ShutterState& instant : state.shutter) {
            if (instant.trees.size() != trees.size())
                throw_internal_error("shutter state with the wrong number of trees");
            std::vector<scene::TreeGeometry> step;
            for (std::size_t i = 0; i < trees.size(); ++i)
                step.push_back(tree_geometry(trees[i], instant.trees[i]));
            g.tree_steps.push_back(std::move(step));
        }
    }
    return g;
}

}  // namespace iamatree::pipeline
