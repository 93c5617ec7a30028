#pragma once
// The motion model every reader produces and every analysis consumes: named 3-D points over
// time in the project's world frame (right-handed, Z up, metres), plus semantic roles.
// Readers (BVH, C3D, synth) convert to this frame and record what they converted from.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace iamatree::motion {

// Semantic body roles. "shoulder" is the glenohumeral joint centre (CMU LeftArm), "clavicle"
// the shoulder girdle (CMU LeftShoulder); "hand" the wrist/hand joint, "*_tip" End Sites.
enum class Role : int {
    Root,
    Pelvis,
    Spine,
    Chest,
    Neck,
    Head,
    HeadTop,
    LeftClavicle,
    RightClavicle,
    LeftShoulder,
    RightShoulder,
    LeftElbow,
    RightElbow,
    LeftHand,
    RightHand,
    LeftHandTip,
    RightHandTip,
    LeftHip,
    RightHip,
    LeftKnee,
    RightKnee,
    LeftAnkle,
    RightAnkle,
    LeftToe,
    RightToe,
    LeftToeTip,
    RightToeTip,
    Count
};
inline constexpr int kRoleCount = static_cast<int>(Role::Count);

// Label table shared by CLI output, override files and marker sets ("left_hand", ...).
std::string_view role_name(Role role);
std::optional<Role> role_from_name(std::string_view name);

struct Motion {
    std::string source;  // file the motion came from ("" for in-memory)
    std::string format;  // "bvh", "c3d", ...
    double fps = 0.0;    // sample rate of `positions` [Hz]
    int frame_count = 0;

    // Body points: joints and End Sites with length, markers, or virtual points (joint centres
    // from a marker set). Dummy roots that never move and zero-length End Sites are not here.
    std::vector<std::string> point_names;
    // Frame-major: positions[frame * point_count() + point]; metres, Z up; NaN = gap.
    std::vector<Vec3> positions;
    // Role -> index into point_names, or -1.
    std::array<int, kRoleCount> roles{};

    // Provenance, reported by `info`.
    std::string units_in;    // "cm", "mm", "m", "in" ... as read or inferred
    std::string up_axis_in;  // "y", "z", ...
    double stature_m = 0.0;  // standing height (rest pose or robust estimate), metres

    Motion() { roles.fill(-1); }
    int point_count() const { return static_cast<int>(point_names.size()); }
    double duration_s() const { return frame_count > 0 ? frame_count / fps : 0.0; }
    const Vec3& at(int frame, int point) const {
        return positions[static_cast<std::size_t>(frame) * point_names.size() + point];
    }
    Vec3& at(int frame, int point) {
        return positions[static_cast<std::size_t>(frame) * point_names.size() + point];
    }
    int role(Role r) const { return roles[static_cast<int>(r)]; }
    bool has(Role r) const { return role(r) >= 0; }
    // Index of a point by name, or -1.
    int find_point(std::string_view name) const;
};

}  // namespace iamatree::motion
