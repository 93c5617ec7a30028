#include "render/path/bark_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "scene/tessellate.h"

namespace iamatree::render {
namespace {
float largest_radius(const scene::TreeGeometry& tree) {
    float r = std::max(tree.trunk.r0, tree.trunk.r1);
    for (const auto& b : tree.branches) r = std::max(r, std::max(b.r0, b.r1));
    return r;
}

// One instant's trees, with the sides chosen on `sizing` (the same for every instant, so the
// time steps share their topology).
scene::Mesh tessellate_trees(const std::vector<scene::TreeGeometry>& trees,
                             const std::vector<scene::TreeGeometry>& sizing,
                             const std::vector<int>& bark_material, std::vector<int>* material) {
    scene::Mesh mesh;
    scene::TessellationOptions o;
    o.quads = true;
    o.segments_per_branch = kRingsPerBranch - 1;
    for (std::size_t i = 0; i < trees.size(); ++i) {
        const float tree_radius = largest_radius(sizing[i]);
        const int mat = i < bark_material.size() ? bark_material[i] : 0;
        auto add = [&](float r0, float r1, auto&& tessellate) {
            o.sides = tube_sides(std::max(r0, r1), tree_radius);
            const std::size_t before = mesh.quads.size();
            tessellate();
            if (material) material->insert(material->end(), mesh.quads.size() - before, mat);
        };
        const auto& trunk = trees[i].trunk;
        add(sizing[i].trunk.r0, sizing[i].trunk.r1,
            [&] { scene::tessellate_trunk(trunk, o, mesh); });
        for (std::size_t k = 0; k < trees[i].branches.size(); ++k) {
            const auto& b = trees[i].branches[k];
            const auto& sb = sizing[i].branches[k];
            add(sb.r0, sb.r1, [&] { scene::tessellate_branch(b, o, mesh); });
        }
    }
    return mesh;
}
}  // namespace

int tube_sides(float radius, float tree_radius) {
    if (!(radius > 0.0f) || !(tree_radius > 0.0f)) return kMinSides;
    const float c = 1.0f - kSilhouetteError * tree_radius / radius;
    if (c <= -1.0f) return kMinSides;
    const float n = std::ceil(static_cast<float>(kPi) / std::acos(std::clamp(c, -1.0f, 1.0f)));
    return std::clamp(static_cast<int>(n), kMinSides, kMaxSides);
}

BarkMesh build_bark_mesh(const scene::FrameGeometry& geometry,
                         const std::vector<int>& bark_material) {
    BarkMesh out;
    const bool moving = geometry.motion_blurred() && geometry.tree_steps.size() >= 2;
    if (!moving) {
        scene::Mesh m =
            tessellate_trees(geometry.trees, geometry.trees, bark_material, &out.material);
        out.quads = std::move(m.quads);
        out.positions.push_back(std::move(m.positions));
        out.normals.push_back(std::move(m.normals));
        return out;
    }
    for (const auto& trees : geometry.tree_steps) {
        if (trees.size() != geometry.trees.size())
            throw_internal_error("motion blur: a shutter instant has another tree count");
        for (std::size_t i = 0; i < trees.size(); ++i)
            if (trees[i].branches.size() != geometry.trees[i].branches.size())
                throw_internal_error("motion blur: a shutter instant has other branches");
        scene::Mesh m = tessellate_trees(trees, geometry.trees, bark_material,
                                         out.positions.empty() ? &out.material : nullptr);
        if (out.positions.empty()) out.quads = std::move(m.quads);
        out.positions.push_back(std::move(m.positions));
        out.normals.push_back(std::move(m.normals));
    }
    return out;
}

Vec3f bark_normal(const BarkMesh& mesh, unsigned prim, float u, float v, float time) {
    const glm::uvec4& q = mesh.quads[prim];
    auto at_step = [&](std::size_t k) {
        const std::vector<Vec3f>& n = mesh.normals[k];
        const Vec3f a = n[q.x] + (n[q.y] - n[q.x]) * u;
        const Vec3f b = n[q.w] + (n[q.z] - n[q.w]) * u;
        return a + (b - a) * v;
    };
    const std::size_t steps = mesh.normals.size();
    if (steps < 2) return at_step(0);
    const float s = std::clamp(time, 0.0f, 1.0f) * static_cast<float>(steps - 1);
    const std::size_t k = std::min(static_cast<std::size_t>(s), steps - 2);
    const float f = s - static_cast<float>(k);
    return at_step(k) * (1.0f - f) + at_step(k + 1) * f;
}

}  // namespace iamatree::render
