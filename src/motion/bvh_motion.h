#pragma once
// A parsed BVH as a Motion: forward kinematics, body-point selection (no dummy roots, no
// zero-length End Sites), units (given or inferred from stature), Y-up -> Z-up, roles.
#include <string>

#include "motion/bvh_reader.h"
#include "motion/load_motion.h"
#include "motion/role_map.h"

namespace iamatree::motion {

// Dummy root (not a body segment, left out of the body points): a ROOT with exactly one child
// joint that either branches into two or more joints (the child is the pelvis; the root carries
// the forward travel or nothing — any channels), unless the root is named hips/pelvis; or whose
// channels are constant over all frames (Bandai joint_Root); with a single frame only when its
// name is root-like ("root", "joint_Root").
bool is_dummy_root(const BvhFile& bvh, int joint);

// Standing height in file units, independent of the pose: bone-length chains head top (or
// head) -> pelvis and ankle -> pelvis (mean of both legs), divided by the fraction of stature
// they cover (ankle height 0.039 H; head joint to vertex 0.066 H when there is no head-top
// End Site; Drillis & Contini). Returns 0 when the roles are missing.
double bvh_stature_raw(const BvhFile& bvh, const RoleArray& node_roles);

// Larger motions (frames x body points) are refused as input errors: 1e7 point-frames are
// 240 MB of positions, e.g. 70 points for 40 min at 60 Hz.
inline constexpr double kMaxPointFrames = 1e7;

Motion bvh_to_motion(const BvhFile& bvh, const LoadOptions& options);
Motion load_bvh_motion(const std::string& path, const LoadOptions& options);

}  // namespace iamatree::motion
