#include "render/path/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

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

}  // namespace iamatree::render
