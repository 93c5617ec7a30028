#pragma once
// Everything a renderer needs of one frame, as pure data (float, world space: Z up, metres).
// Built by pipeline/ from the simulation; renderers (path, raster) see only this plus the scene
// description — never motion files, descriptors or the simulation.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace iamatree::scene {

// The trunk: a straight generalized cylinder, radius linear from r0 (at p0) to r1 (at p1).
// Materials are not here: the renderer maps each tree's TreeSpec::bark_material /
// leaf_material names (FrameGeometry::trees[i] is the scene's trees[i]) to its own table.
struct TrunkGeometry {
    Vec3f p0{0.0f}, p1{0.0f, 0.0f, 1.0f};
    float r0 = 0.05f, r1 = 0.03f;
};

// A branch: generalized cylinder around the cubic Hermite curve of the paper's equation (1),
// p(t) = (2t³-3t²+1)p0 + (t³-2t²+t)m0 + (-2t³+3t²)p1 + (t³-t²)m1, radius linear r0 -> r1.
struct BranchGeometry {
    Vec3f p0{0.0f}, m0{0.0f, 0.0f, 1.0f}, p1{0.0f}, m1{0.0f, 0.0f, -1.0f};
    float r0 = 0.03f, r1 = 0.01f;
};

// A leaf billboard. The renderer faces it to the camera and rotates it about the view axis by
// angle = dot(camera up, velocity) (the paper's rule).
struct LeafGeometry {
    std::uint64_t id = 0;  // stable across frames: (tree, emitter, index)
    int tree = 0;          // index into FrameGeometry::trees (and the scene's [[tree]] list)
    Vec3f position{0.0f};
    Vec3f velocity{0.0f};
    float size = 0.05f;              // edge length of the quad [m]
    Vec3f albedo{0.3f, 0.5f, 0.1f};  // linear Rec.709 reflectance, each channel in [0, 1]
};

struct TreeGeometry {
    TrunkGeometry trunk;
    std::vector<BranchGeometry> branches;
};

// A stick-figure performer ([[performer]]): bones are capsules (round cones) between two joint
// centres, joints spheres. FrameGeometry::performers[i] is the scene's performers[i]; the
// renderer maps its PerformerSpec::material name like the trees' bark.
struct BoneGeometry {
    Vec3f p0{0.0f}, p1{0.0f};
    float radius = 0.02f;
};
struct JointGeometry {
    Vec3f centre{0.0f};
    float radius = 0.035f;
};
struct PerformerGeometry {
    std::vector<BoneGeometry> bones;
    std::vector<JointGeometry> joints;
};

struct FrameGeometry {
    int frame = 0;
    double time_s = 0.0;
    std::vector<TreeGeometry> trees;
    std::vector<LeafGeometry> leaves;  // all trees' leaves
    std::vector<PerformerGeometry> performers;

    // Motion blur (docs/RENDERING.md "Motion blur"). The shutter is open over
    // [shutter_open_s, shutter_close_s] (absolute seconds, around time_s); equal = a sharp frame.
    // tree_steps: the trees at equally spaced instants of that interval (front = open,
    // back = close; 2 or more, each with the same trees and branches as `trees`), or empty =
    // the trees hold still. Leaves move linearly: position + velocity (t - time_s).
    // Performers are sharp (at time_s).
    double shutter_open_s = 0.0, shutter_close_s = 0.0;
    std::vector<std::vector<TreeGeometry>> tree_steps;
    bool motion_blurred() const { return shutter_close_s > shutter_open_s; }
    // The camera this frame is seen through when the scene camera moves (keys or framing, set by
    // pipeline/scene_camera.h); none = the scene's camera. Renderers use it for the frame's
    // rays or matrices, leaf facing and EXR metadata alike.
    std::optional<Camera> camera;
};

}  // namespace iamatree::scene
