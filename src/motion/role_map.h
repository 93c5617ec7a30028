#pragma once
// Semantic roles for a skeleton: by joint-name aliases (CMU/LaFAN1/Mixamo-like "LeftArm",
// Bandai-style "UpperArm_L", "lshoulder"/"lcollar", ...; docs/DESCRIPTORS.md spec §5.3), then by
// hierarchy shape for whatever is still missing, then an optional TOML override file.
#include <array>
#include <string>
#include <vector>

#include "motion/motion.h"

namespace iamatree::motion {

// One node of a skeleton (BVH joint or End Site) as seen by the role mapper.
struct SkeletonNode {
    std::string name;
    int parent = -1;
    bool end_site = false;
    bool is_point = true;  // false for dummy roots and zero-length End Sites (never get a role)
};
using RoleArray = std::array<int, kRoleCount>;  // role -> node index or -1

// Roles by name, then by shape. `pose` gives one frame of node positions in the project frame
// (Z up), used to tell left from right in the shape fallback (left = up x forward, forward
// from the toes). Nodes must be in parent-before-child order.
RoleArray map_roles(const std::vector<SkeletonNode>& nodes, const std::vector<Vec3>& pose);

// Applies a TOML override file:   [roles]  left_hand = "LHand"   head_top = "Head_end"
// (role names as motion.h's role_name; value = a node name, or "" to clear the role).
// Unknown roles, unknown names or non-point nodes are input errors with file:line.
void apply_role_overrides(const std::string& toml_path, const std::vector<SkeletonNode>& nodes,
                          RoleArray& roles);

// Lower-cased name without namespace prefix ("mixamorig:") and separators, with the side
// split off: "Shoulder_L" -> {'L', "shoulder"}, "LeftUpLeg" -> {'L', "upleg"}, "Hips" -> {0,
// "hips"}.
struct NameParts {
    char side = 0;  // 'L', 'R' or 0
    std::string base;
};
NameParts split_joint_name(const std::string& name);

}  // namespace iamatree::motion
