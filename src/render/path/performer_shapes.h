#pragma once
// The stick-figure performers of a frame (FrameGeometry::performers) as Embree geometry, traced
// exactly: bones as round linear curves (a cone between two spheres, radius per vertex), joints
// as sphere points. Re-created every frame (a figure moves every frame; ~100 primitives).
#include <embree3/rtcore.h>

#include <vector>

#include "scene/frame_geometry.h"

namespace iamatree::render {

struct PerformerShapes {
    RTCGeometry bones = nullptr;                     // nullptr when the frame has no bones
    RTCGeometry joints = nullptr;                    // nullptr when it has no joints (or radius 0)
    std::vector<int> bone_material, joint_material;  // primID -> material index
};

// `materials[i]` is the material of performers[i] (the last entry for any further ones).
// Committed geometries, owned by the caller (rtcReleaseGeometry after attaching).
PerformerShapes build_performer_shapes(RTCDevice device, const scene::FrameGeometry& geometry,
                                       const std::vector<int>& materials);

}  // namespace iamatree::render
