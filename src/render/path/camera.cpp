#include "render/path/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "render/path/fast_trig.h"
#include "scene/camera_projection.h"

namespace iamatree::render {

Camera::Camera(const scene::Camera& desc, int width, int height)
    : m_width(width), m_height(height) {
    const scene::CameraFrame frame = scene::camera_frame(desc);  // validates the camera
    m_position = Vec3f(frame.position);
    m_forward = Vec3f(frame.forward);
    m_right = Vec3f(frame.right);
    m_up = Vec3f(frame.up);
    m_tan_half_fov = static_cast<float>(std::tan(glm::radians(desc.fov_deg) * 0.5));
    m_aspect = static_cast<float>(width) / static_cast<float>(height);
    m_lens_radius = static_cast<float>(desc.aperture_radius);
    m_focus_distance =
        static_cast<float>(desc.focus_distance > 0.0 ? desc.focus_distance : frame.distance);
    m_world_to_camera = scene::world_to_camera(desc);
    m_world_to_ndc = scene::world_to_ndc(desc, width, height);
}

CameraRay Camera::generate(Vec2f film_xy, Vec2f lens_uv) const {
    // Screen point on the plane at distance 1: sx, sy in [-1,1] scaled by tan(fov/2) (and aspect).
    const float sx =
        (2.0f * film_xy.x / static_cast<float>(m_width) - 1.0f) * m_tan_half_fov * m_aspect;
    const float sy = (1.0f - 2.0f * film_xy.y / static_cast<float>(m_height)) * m_tan_half_fov;
    Vec3f dir = m_forward + sx * m_right + sy * m_up;
    if (m_lens_radius <= 0.0f) return {m_position, glm::normalize(dir)};
    // Thin lens: aim at the point where the pinhole ray meets the focal plane (distance along
    // the view axis = focus distance), from a uniformly sampled point on the lens disc.
    const Vec3f focus = m_position + dir * m_focus_distance;  // dir has unit forward component
    const float r = m_lens_radius * std::sqrt(lens_uv.x);
    float sin_p, cos_p;
    sincos_turns(lens_uv.y, sin_p, cos_p);
    const Vec3f origin = m_position + r * cos_p * m_right + r * sin_p * m_up;
    return {origin, glm::normalize(focus - origin)};
}

}  // namespace iamatree::render
