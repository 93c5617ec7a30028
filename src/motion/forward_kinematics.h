#pragma once
// Forward kinematics of a parsed BVH: world positions of every joint and End Site, in the
// file's units and axes. Local transform of a joint = translate(OFFSET, with each position
// channel *replacing* its OFFSET component) * R, where R is the product of the rotation
// channels in channel order (column vectors, intrinsic rotations, degrees), as BVH defines:
// "Zrotation Xrotation Yrotation" gives R = Rz * Rx * Ry. World = parent world * local.
#include <vector>

#include "motion/bvh_reader.h"

namespace iamatree::motion {

// Frame-major world positions: out[frame * joints.size() + joint] (End Sites included).
std::vector<Vec3> bvh_world_positions(const BvhFile& bvh);

// Positions of one frame into out (size joints.size()); frame = -1 gives the rest pose
// (OFFSETs only, no channel values).
void bvh_frame_positions(const BvhFile& bvh, int frame, Vec3* out);

// Local translation of a joint at a frame (OFFSET with position channels substituted);
// frame = -1 gives the OFFSET. Used for bone lengths.
Vec3 bvh_local_translation(const BvhFile& bvh, const BvhJoint& joint, int frame);

}  // namespace iamatree::motion
