#pragma once
// camera.frame (docs/SCENES.md "Camera moves, framing and shots"): the camera position that makes
// what is framed fill the film tightly, for a given view direction, vertical fov and aspect.
//
// What is framed is a set of spheres (trunk and branch samples with their radii, leaves with half
// their diagonal, performer bones and joints). For a fixed camera orientation (right r, up u,
// forward f) and the frustum's half-angle tangents shrunk by the margin (tx, ty), a sphere
// (p, ρ) is inside the frustum iff for each side plane normal n ∈ {r - tx·f, -r - tx·f,
// u - ty·f, -u - ty·f}: n·c >= n·p + ρ|n|, which is linear in the camera position c. So the
// tightest camera is found exactly from the four support values d_k = max over spheres: the
// left/right pair fixes c's r coordinate and one depth, the top/bottom pair c's u coordinate and
// another depth, and the camera stands at the farther of the two depths. The bounds then touch
// both edges of the tighter direction and are centred in the other.
#include <vector>

#include "scene/camera_move.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::pipeline {

struct FramedSphere {
    Vec3 centre{0.0};
    double radius = 0.0;
};

// The spheres `framing` frames in one frame's geometry (FrameGeometry::trees[i] is the scene's
// trees[i], leaves carry their tree, performers[i] the scene's performers[i]).
void add_framed_spheres(const scene::FrameGeometry& geometry, const scene::CameraFraming& framing,
                        std::vector<FramedSphere>& out);

// The view the framing keeps: `camera` itself if framing.has_direction, else `camera` turned to
// the default view (scene::kDefaultFramingAzimuthDeg, kDefaultFramingElevationDeg).
scene::Camera framing_view(const scene::Camera& camera, const scene::CameraFraming& framing);

// Accumulates spheres for one fixed view, then gives the fitted camera.
class FramingFit {
public:
    // `view` gives the orientation (look_at - position, up) and the vertical fov; width/height
    // the film's aspect; margin the fraction of the film's width and height kept free per side.
    FramingFit(const scene::Camera& view, int width, int height, double margin);
    void add(const FramedSphere& sphere);
    bool empty() const { return m_count == 0; }
    // `view` moved so the spheres fill the film (its look_at at the middle of their depth range,
    // so a focus_distance of 0 focuses there). Throws an internal error when empty.
    scene::Camera camera() const;

private:
    scene::Camera m_view;
    Vec3 m_right, m_up, m_forward;
    Vec3 m_normals[4];
    double m_support[4];
    double m_depth_min, m_depth_max;
    double m_tx, m_ty;
    long m_count = 0;
};

}  // namespace iamatree::pipeline
