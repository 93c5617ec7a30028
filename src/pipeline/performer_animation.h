#pragma once
// A scene's stick-figure performers ([[performer]]), animated on the trees' time base: each
// motion is loaded (motion::load_motion with the spec's units / up_axis), resampled to the
// output fps (output frame f is at t = f / fps, like the trees' frames; past its end a motion
// holds its last pose) and placed (position, yaw, scale about the ground projection of its
// root at frame 0). Bones come from the roles (motion::Role), the same list for BVH and C3D,
// since Motion keeps no parent links. Not in the simulation cache: rebuilt from the motion
// files whenever frames are rendered (also with `render --cache`).
#include <vector>

#include "motion/motion.h"
#include "scene/frame_geometry.h"
#include "scene/performer_spec.h"

namespace iamatree::pipeline {

// The role chains a stick figure is drawn from: consecutive roles present in the motion are
// joined by a bone (a missing role is skipped, so "chest" falls back to "spine"), and each
// limb hangs from the first present role of its `attach` list.
struct RoleChain {
    std::vector<motion::Role> attach;  // first present one starts the chain ({} = none)
    std::vector<motion::Role> roles;
};
const std::vector<RoleChain>& stick_figure_chains();

// Point-index pairs (into motion.point_names) of the bones of `m`, in chain order; a pair is
// never a point with itself. Throws an input error naming the file when fewer than two roles
// are found (nothing to draw).
std::vector<std::pair<int, int>> stick_figure_bones(const motion::Motion& m);

class PerformerAnimation {
public:
    // Throws iamatree::Error (input) for unreadable motions and bad load options (with the
    // scene file:line of the key).
    static PerformerAnimation load(const std::vector<scene::PerformerSpec>& performers, double fps);

    int frame_count() const;  // frames of the longest motion at the output fps
    double fps() const { return m_fps; }
    // Appends FrameGeometry::performers for output frame `frame` (>= 0): one entry per spec,
    // bones and joints with a NaN end (a marker gap) left out of that frame.
    void add_to(scene::FrameGeometry& geometry, int frame) const;

private:
    struct Figure {
        motion::Motion motion;  // resampled to fps, placed in the world
        std::vector<std::pair<int, int>> bones;
        std::vector<int> joints;  // points used by any bone
        float bone_radius = 0.02f, joint_radius = 0.035f;
    };
    double m_fps = 25.0;
    std::vector<Figure> m_figures;
};

}  // namespace iamatree::pipeline
