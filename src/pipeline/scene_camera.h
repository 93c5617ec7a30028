#pragma once
// The camera of every output frame (docs/SCENES.md "Camera moves, framing and shots"): the
// scene's still camera, its [[camera.key]]s evaluated at the frame's time (f / render.fps), or
// camera.frame fitted to what it frames — once over every frame of the animation
// (frame_over = "animation") or to the frame's own geometry ("frame"). render and export set
// FrameGeometry::camera from it, so both renderers and the exporters see the same camera.
#include <optional>
#include <string>

#include "pipeline/animation_framing.h"
#include "pipeline/performer_animation.h"
#include "pipeline/scene_animation.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::pipeline {

class SceneCamera {
public:
    // `animation` / `performers` may be null (a scene without trees / performers). Framing over
    // the animation walks every frame's geometry here, once. Throws an input error (the scene
    // file) when nothing framed is found in any frame.
    SceneCamera(const scene::Scene& scene, const SceneAnimation* animation,
                const PerformerAnimation* performers);
    // Framing over the animation already fed with every frame (a render while simulating).
    SceneCamera(const scene::Scene& scene, const AnimationFraming& framing);

    // The camera of output frame `frame`, whose geometry (trees and performers) is `geometry`.
    scene::Camera at(int frame, const scene::FrameGeometry& geometry) const;

private:
    explicit SceneCamera(const scene::Scene& scene);  // the scene's camera and moves, unfitted
    scene::Camera m_camera;
    scene::CameraMove m_move;
    double m_fps = 25.0;
    int m_width = 1, m_height = 1;
    std::optional<scene::Camera> m_fitted;  // framing over the whole animation
};

}  // namespace iamatree::pipeline
