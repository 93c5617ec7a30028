#include "pipeline/scene_camera.h"

#include <algorithm>

#include "core/error.h"
#include "pipeline/animation_framing.h"
#include "pipeline/camera_framing.h"
#include "scene/camera_keys.h"

namespace iamatree::pipeline {

SceneCamera::SceneCamera(const scene::Scene& scene)
    : m_camera(scene.camera),
      m_move(scene.camera_move),
      m_fps(scene.render.fps),
      m_width(scene.render.width),
      m_height(scene.render.height) {}

SceneCamera::SceneCamera(const scene::Scene& scene, const SceneAnimation* animation,
                         const PerformerAnimation* performers)
    : SceneCamera(scene) {
    if (!frames_over_animation(scene)) return;
    const int frames = std::max(animation ? animation->frame_count() : 0,
                                performers ? performers->frame_count() : 0);
    AnimationFraming framing(scene);
    for (int f = 0; f < frames; ++f) {
        scene::FrameGeometry g;
        if (animation && f < animation->frame_count()) g = animation->frame_geometry(f);
        if (performers) performers->add_to(g, f);
        framing.add(g);
    }
    m_fitted = framing.camera();
}

SceneCamera::SceneCamera(const scene::Scene& scene, const AnimationFraming& framing)
    : SceneCamera(scene) {
    m_fitted = framing.camera();
}

scene::Camera SceneCamera::at(int frame, const scene::FrameGeometry& geometry) const {
    if (m_fitted) return *m_fitted;
    if (!m_move.keys.keys.empty())
        return scene::camera_at_time(m_camera, m_move.keys, static_cast<double>(frame) / m_fps);
    if (!m_move.framing.enabled()) return m_camera;
    // Framing at the frame: this frame's bounds alone; a frame with nothing framed (a performer
    // not yet on stage) keeps the still camera rather than failing the run.
    FramingFit fit(framing_view(m_camera, m_move.framing), m_width, m_height,
                   m_move.framing.margin);
    std::vector<FramedSphere> spheres;
    add_framed_spheres(geometry, m_move.framing, spheres);
    for (const FramedSphere& s : spheres) fit.add(s);
    return fit.empty() ? m_camera : fit.camera();
}

}  // namespace iamatree::pipeline
