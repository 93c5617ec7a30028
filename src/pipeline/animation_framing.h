#pragma once
// camera.frame with frame_over = "animation": one still camera fitted to what is framed in every
// frame of the clip (pipeline/camera_framing.h), fed one frame at a time. SceneCamera feeds it
// from a finished animation; a render feeds it while simulating (AnimationOptions::each_frame),
// so the frames before the rendered ones need not be kept for it.
#include <vector>

#include "pipeline/camera_framing.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::pipeline {

// The scene frames over the whole animation (camera.frame set, frame_over = "animation").
bool frames_over_animation(const scene::Scene& scene);

class AnimationFraming {
public:
    explicit AnimationFraming(const scene::Scene& scene);
    // One frame's geometry (trees, leaves and performers), in frame order.
    void add(const scene::FrameGeometry& geometry);
    // The fitted camera; an input error (the scene file) when no frame had anything framed.
    scene::Camera camera() const;

private:
    scene::CameraFraming m_framing;
    std::string m_file;
    FramingFit m_fit;
    std::vector<FramedSphere> m_spheres;  // one frame's, reused
};

}  // namespace iamatree::pipeline
