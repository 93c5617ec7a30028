#pragma once
// Triangle meshes of a frame's geometry, for export (OBJ, Embree XML) and for tests:
// generalized cylinders (trunk: straight, two radii; branch: swept along the Hermite curve of
// equation (1), radius linear in t) as closed, watertight tubes with capped ends, and leaf
// billboards as camera-facing quads.
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::scene {

struct Mesh {
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals;         // one per position (smooth)
    std::vector<glm::uvec3> triangles;  // counter-clockwise seen from outside
    // With TessellationOptions::quads, the faces instead: (r,s), (r,s+1), (r+1,s+1), (r+1,s)
    // around the tube; a cap triangle as a quad with its last index repeated (Embree's encoding).
    std::vector<glm::uvec4> quads;
};

struct TessellationOptions {
    int sides = 12;                // vertices around each ring
    int segments_per_branch = 16;  // rings along a branch minus one (uniform in t)
    bool caps = true;              // close both ends (watertight)
    // Faces as quads (Mesh::quads, for the path tracer's quad BVH). Caps then get rings of
    // their own carrying the cap's normal, so normals interpolated over any face stay smooth
    // on the tube and flat on the cap.
    bool quads = false;
};

// Appends a tube to `mesh`. Trunk: axis p0 -> p1. Branch: rings at t = i/segments on the curve,
// oriented by a rotation-minimising frame (projection of the previous normal onto the new
// ring plane), so the tube does not twist.
void tessellate_trunk(const TrunkGeometry& trunk, const TessellationOptions& options, Mesh& mesh);
void tessellate_branch(const BranchGeometry& branch, const TessellationOptions& options,
                       Mesh& mesh);

// A leaf billboard's corners (counter-clockwise as seen from the camera) and its uvs
// (0,0),(1,0),(1,1),(0,1). The quad lies in the plane through the leaf centre orthogonal to the
// view axis (camera position -> leaf centre), edge `size`, its up edge the camera up vector
// rotated about the view axis by angle = dot(camera up, velocity) [rad] (the paper's rule).
struct LeafQuad {
    Vec3f corners[4];
};
LeafQuad leaf_quad(const LeafGeometry& leaf, const Camera& camera);

}  // namespace iamatree::scene
