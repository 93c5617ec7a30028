#pragma once
// Trunks and branches for the path tracer: the generalized cylinders of scene/tessellate.h as
// one quad mesh, which joins the leaf quads in Embree's quad BVH (one traversal per ray).
// Round Bézier curves traced the same trees at ~1.35× the CPU per frame: Embree keeps curves in
// a BVH of their own, every ray traverses both, and a curve test is iterative
// (docs/PERFORMANCE.md "Bark as quads").
//
// Accuracy: each tube gets sides ∝ √(its radius / the tree's largest radius), so every tube's
// silhouette deviates from the true circle by the same absolute distance, kSilhouetteError of
// the tree's largest radius (0.2 %: 0.2 mm on a 10 cm trunk), and shading uses the smooth ring
// normals interpolated over the quad. Branches are cut into kRingsPerBranch - 1 pieces along
// the Hermite curve.
#include <vector>

#include "core/math.h"
#include "scene/frame_geometry.h"

namespace iamatree::render {

inline constexpr float kSilhouetteError = 0.002f;  // of the tree's largest radius
inline constexpr int kMinSides = 6, kMaxSides = 64;
inline constexpr int kRingsPerBranch = 17;

// Vertices around a tube of radius `radius` on a tree whose largest radius is `tree_radius`:
// the least n with r (1 - cos(π/n)) <= kSilhouetteError · tree_radius, within [min, max].
int tube_sides(float radius, float tree_radius);

struct BarkMesh {
    // One vertex/normal array per time step (1 = still; motion blur: FrameGeometry::tree_steps),
    // all with the same topology.
    std::vector<std::vector<Vec3f>> positions, normals;
    std::vector<glm::uvec4> quads;
    std::vector<int> material;  // per quad
    std::size_t steps() const { return positions.size(); }
};

// bark_material[i]: material of tree i (0 when missing).
BarkMesh build_bark_mesh(const scene::FrameGeometry& geometry,
                         const std::vector<int>& bark_material);

// The smooth normal at (u, v) of quad `prim` (Embree's quad parametrization: p0 + u (p1 - p0) +
// v (p3 - p0), bilinear), at shutter instant `time` in [0, 1] (linear between time steps).
// Not normalized.
Vec3f bark_normal(const BarkMesh& mesh, unsigned prim, float u, float v, float time);

}  // namespace iamatree::render
