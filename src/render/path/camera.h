#pragma once
// Pinhole / thin-lens camera. Film coordinates: x right, y down, in pixels, (0,0) the top-left
// corner of the image. Camera space: +X right, +Y up, looking down -Z (OpenGL/OpenEXR).
#include "core/math.h"
#include "scene/scene.h"

namespace iamatree::render {

struct CameraRay {
    Vec3f origin, direction;  // direction unit length
    float time = 0.0f;        // in the shutter interval, 0 = open .. 1 = close (motion blur)
};

class Camera {
public:
    Camera(const scene::Camera& desc, int width, int height);
    // film_xy in pixels; lens_uv in [0,1)² (ignored for a pinhole).
    CameraRay generate(Vec2f film_xy, Vec2f lens_uv) const;
    // A thin lens (aperture > 0): only then does generate() read lens_uv.
    bool has_lens() const { return m_lens_radius > 0.0f; }

    Vec3f position() const { return m_position; }
    Vec3f forward() const { return m_forward; }
    Vec3f right() const { return m_right; }
    Vec3f up() const { return m_up; }
    Mat4f world_to_camera() const { return m_world_to_camera; }
    Mat4f world_to_ndc() const { return m_world_to_ndc; }

private:
    Vec3f m_position, m_forward, m_right, m_up;
    float m_tan_half_fov = 0, m_aspect = 1, m_lens_radius = 0, m_focus_distance = 1;
    int m_width = 1, m_height = 1;
    Mat4f m_world_to_camera{1.0f}, m_world_to_ndc{1.0f};
};

}  // namespace iamatree::render
