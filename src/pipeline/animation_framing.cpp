#include "pipeline/animation_framing.h"

#include "core/error.h"

namespace iamatree::pipeline {

bool frames_over_animation(const scene::Scene& scene) {
    const scene::CameraFraming& framing = scene.camera_move.framing;
    return framing.enabled() && framing.over == scene::FrameOver::Animation;
}

AnimationFraming::AnimationFraming(const scene::Scene& scene)
    : m_framing(scene.camera_move.framing),
      m_file(scene.file),
      m_fit(framing_view(scene.camera, m_framing), scene.render.width, scene.render.height,
            m_framing.margin) {}

void AnimationFraming::add(const scene::FrameGeometry& geometry) {
    m_spheres.clear();
    add_framed_spheres(geometry, m_framing, m_spheres);
    for (const FramedSphere& s : m_spheres) m_fit.add(s);
}

scene::Camera AnimationFraming::camera() const {
    if (m_fit.empty())
        throw_input_error(m_file, 0,
                          "camera.frame: nothing to frame in any frame of the animation (expected "
                          "trees or performers with geometry)");
    return m_fit.camera();
}

}  // namespace iamatree::pipeline
