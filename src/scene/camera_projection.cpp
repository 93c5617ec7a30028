#include "scene/camera_projection.h"

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace iamatree::scene {
namespace {
glm::dmat4 view_matrix(const Camera& camera) {
    const CameraFrame f = camera_frame(camera);
    return glm::lookAt(camera.position, camera.look_at, f.up);
}
}  // namespace

CameraFrame camera_frame(const Camera& camera) {
    CameraFrame f;
    f.position = camera.position;
    Vec3 fwd = camera.look_at - camera.position;
    f.distance = glm::length(fwd);
    if (!(f.distance > 1e-9))
        throw_input_error(SourceLoc{}, "camera position equals look_at (expected distinct points)");
    fwd /= f.distance;
    Vec3 right = glm::cross(fwd, camera.up);
    if (!(glm::length(right) > 1e-9))
        throw_input_error(SourceLoc{},
                          "camera up is parallel to the view direction (expected a different up)");
    right = glm::normalize(right);
    if (!(camera.fov_deg > 0.0 && camera.fov_deg < 180.0))
        throw_input_error(SourceLoc{}, "camera fov_deg out of range (expected 0 < fov < 180)");
    f.forward = fwd;
    f.right = right;
    f.up = glm::cross(right, fwd);
    return f;
}

Mat4f world_to_camera(const Camera& camera) { return Mat4f(view_matrix(camera)); }

Mat4f world_to_ndc(const Camera& camera, int width, int height) {
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::dmat4 proj = glm::perspective(
        glm::radians(camera.fov_deg), static_cast<double>(aspect), kProjectionNear, kProjectionFar);
    return Mat4f(proj * view_matrix(camera));
}

}  // namespace iamatree::scene
