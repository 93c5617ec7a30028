#include "scene/performer_mesh.h"

#include <algorithm>
#include <cmath>

namespace iamatree::scene {

void tessellate_sphere(const JointGeometry& joint, int sides, Mesh& mesh) {
    const int slices = std::max(3, sides);
    const int stacks = std::max(2, slices / 2);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    // Rings from the north pole (stack 0) to the south pole (stack `stacks`), each with
    // slices + 1 vertices (the seam duplicated) so the index arithmetic stays uniform.
    for (int i = 0; i <= stacks; ++i) {
        const double theta = kPi * i / stacks;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2.0 * kPi * j / slices;
            const Vec3f n(static_cast<float>(std::sin(theta) * std::cos(phi)),
                          static_cast<float>(std::sin(theta) * std::sin(phi)),
                          static_cast<float>(std::cos(theta)));
            mesh.positions.push_back(joint.centre + joint.radius * n);
            mesh.normals.push_back(n);
        }
    }
    auto idx = [&](int i, int j) {
        return base + static_cast<std::uint32_t>(i * (slices + 1) + j);
    };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            // Counter-clockwise seen from outside (phi grows counter-clockwise about +Z).
            if (i > 0) mesh.triangles.emplace_back(idx(i, j), idx(i + 1, j), idx(i, j + 1));
            if (i + 1 < stacks)
                mesh.triangles.emplace_back(idx(i, j + 1), idx(i + 1, j), idx(i + 1, j + 1));
        }
}

void tessellate_performer(const PerformerGeometry& performer, const TessellationOptions& options,
                          Mesh& mesh) {
    for (const BoneGeometry& b : performer.bones) {
        if (!(glm::length(b.p1 - b.p0) > 1e-6f)) continue;  // a zero-length bone has no axis
        tessellate_trunk({b.p0, b.p1, b.radius, b.radius}, options, mesh);
    }
    for (const JointGeometry& j : performer.joints)
        if (j.radius > 0.0f) tessellate_sphere(j, options.sides, mesh);
}

}  // namespace iamatree::scene
