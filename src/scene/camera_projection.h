#pragma once
// The one definition of how the scene camera projects the world, shared by the path tracer
// (which shoots rays through pixel centres) and the raster renderer (which draws with the same
// matrix), so a world point lands on the same pixel in both. Conventions: camera space +X right,
// +Y up, looking down -Z (OpenGL / OpenEXR); NDC in [-1, 1], x = -1 the left edge, y = +1 the top.
#include "core/math.h"
#include "scene/scene.h"

namespace iamatree::scene {

// Near and far planes of world_to_ndc [m]: the EXR's worldToNDC and the raster depth range.
inline constexpr double kProjectionNear = 0.01;
inline constexpr double kProjectionFar = 1000.0;

// The camera's orthonormal frame (right-handed: right = forward × up). Throws an input error
// when position == look_at, up is parallel to the view direction or fov_deg is outside (0, 180).
struct CameraFrame {
    Vec3 position, forward, right, up;  // unit vectors
    double distance = 1.0;              // |look_at - position|
};
CameraFrame camera_frame(const Camera& camera);

// glm::lookAt of the camera frame.
Mat4f world_to_camera(const Camera& camera);
// Perspective (vertical fov_deg, aspect width/height, kProjectionNear..kProjectionFar) · view.
Mat4f world_to_ndc(const Camera& camera, int width, int height);

}  // namespace iamatree::scene
