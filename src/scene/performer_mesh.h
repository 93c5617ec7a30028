#pragma once
// Triangle mesh of a stick-figure performer (FrameGeometry::performers), for the raster renderer
// and exporters: each bone a capped cylinder (tessellate_trunk with equal radii), each joint a
// low-poly UV sphere. The path tracer traces the same shapes exactly (round cones and spheres).
#include "scene/frame_geometry.h"
#include "scene/tessellate.h"

namespace iamatree::scene {

// Sphere resolution: `sides` slices around +Z, sides / 2 stacks pole to pole.
void tessellate_sphere(const JointGeometry& joint, int sides, Mesh& mesh);
// Appends every bone and joint of `performer` (options.sides around each bone and joint).
void tessellate_performer(const PerformerGeometry& performer, const TessellationOptions& options,
                          Mesh& mesh);

}  // namespace iamatree::scene
