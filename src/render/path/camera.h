#pragma once
// Pinhole / thin-lens camera. Film coordinates: x right, y down, in pixels, (0,0) the top-left
// corner of the image. Camera space: +X right, +Y up, looking down -Z (OpenGL/OpenEXR).
#include <cmath>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "core/math.h"
#include "render/path/fast_trig.h"
#include "scene/scene.h"

namespace iamatree::render {

struct CameraRay {
    Vec3f origin, direction;  // direction unit length
    float time = 0.0f;        // in the shutter interval, 0 = open .. 1 = close (motion blur)
};

class Camera {
public:
    Camera(const scene::Camera& desc, int width, int height);
    // film_xy in pixels; lens_uv in [0,1)² (ignored for a pinhole). Inline (below): as a call,
    // the returned ray went through memory and its copy into the packet stalled on store
    // forwarding.
    CameraRay generate(Vec2f film_xy, Vec2f lens_uv) const;
    // The same ray written straight into the caller's arrays (the pixel loop's packet): no
    // CameraRay assembled on the stack and copied out in 16-byte pieces, which stalled on store
    // forwarding. time is the caller's.
    void generate(Vec2f film_xy, Vec2f lens_uv, Vec3f& origin, Vec3f& direction) const;
    // Four rays at once: a pinhole's in SSE2 lanes (the same operations, so the same bits as
    // generate(), and four sqrt → divide chains in one), a thin lens's one by one.
    void generate4(const float film_x[4], const float film_y[4], const Vec2f lens_uv[4],
                   Vec3f origin[4], Vec3f direction[4]) const;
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

inline CameraRay Camera::generate(Vec2f film_xy, Vec2f lens_uv) const {
    CameraRay ray;
    generate(film_xy, lens_uv, ray.origin, ray.direction);
    return ray;
}

inline void Camera::generate(Vec2f film_xy, Vec2f lens_uv, Vec3f& origin, Vec3f& direction) const {
    // Screen point on the plane at distance 1: sx, sy in [-1,1] scaled by tan(fov/2) (and aspect).
    const float sx =
        (2.0f * film_xy.x / static_cast<float>(m_width) - 1.0f) * m_tan_half_fov * m_aspect;
    const float sy = (1.0f - 2.0f * film_xy.y / static_cast<float>(m_height)) * m_tan_half_fov;
    Vec3f dir = m_forward + sx * m_right + sy * m_up;
    if (m_lens_radius <= 0.0f) {
        origin = m_position;
        direction = glm::normalize(dir);
        return;
    }
    // Thin lens: aim at the point where the pinhole ray meets the focal plane (distance along
    // the view axis = focus distance), from a uniformly sampled point on the lens disc.
    const Vec3f focus = m_position + dir * m_focus_distance;  // dir has unit forward component
    const float r = m_lens_radius * std::sqrt(lens_uv.x);
    float sin_p, cos_p;
    sincos_turns(lens_uv.y, sin_p, cos_p);
    const Vec3f o = m_position + r * cos_p * m_right + r * sin_p * m_up;
    origin = o;
    direction = glm::normalize(focus - o);
}

inline void Camera::generate4(const float film_x[4], const float film_y[4], const Vec2f lens_uv[4],
                              Vec3f origin[4], Vec3f direction[4]) const {
#if defined(__SSE2__)
    if (m_lens_radius <= 0.0f) {
        const __m128 one = _mm_set1_ps(1.0f), two = _mm_set1_ps(2.0f),
                     tan = _mm_set1_ps(m_tan_half_fov);
        const __m128 sx =
            _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(_mm_div_ps(_mm_mul_ps(two, _mm_loadu_ps(film_x)),
                                                        _mm_set1_ps(static_cast<float>(m_width))),
                                             one),
                                  tan),
                       _mm_set1_ps(m_aspect));
        const __m128 sy =
            _mm_mul_ps(_mm_sub_ps(one, _mm_div_ps(_mm_mul_ps(two, _mm_loadu_ps(film_y)),
                                                  _mm_set1_ps(static_cast<float>(m_height)))),
                       tan);
        auto axis = [&](float f, float r, float u) {  // forward + sx·right + sy·up, one axis
            return _mm_add_ps(_mm_add_ps(_mm_set1_ps(f), _mm_mul_ps(sx, _mm_set1_ps(r))),
                              _mm_mul_ps(sy, _mm_set1_ps(u)));
        };
        const __m128 dx = axis(m_forward.x, m_right.x, m_up.x),
                     dy = axis(m_forward.y, m_right.y, m_up.y),
                     dz = axis(m_forward.z, m_right.z, m_up.z);
        // glm::normalize: v · (1 / sqrt((x² + y²) + z²))
        const __m128 inv = _mm_div_ps(
            one, _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)),
                                        _mm_mul_ps(dz, dz))));
        alignas(16) float x[4], y[4], z[4];
        _mm_store_ps(x, _mm_mul_ps(dx, inv));
        _mm_store_ps(y, _mm_mul_ps(dy, inv));
        _mm_store_ps(z, _mm_mul_ps(dz, inv));
        for (int j = 0; j < 4; ++j) {
            origin[j] = m_position;
            direction[j] = Vec3f(x[j], y[j], z[j]);
        }
        return;
    }
#endif
    for (int j = 0; j < 4; ++j)
        generate({film_x[j], film_y[j]}, lens_uv[j], origin[j], direction[j]);
}

}  // namespace iamatree::render
