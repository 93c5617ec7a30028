#pragma once
// The demo performer's body: a CMU/Mixamo-like hierarchy of 21 joints (Hips root with 6
// channels, 3 rotation channels ZXY below it), Y up, centimetres, stature 1.75 m, arms hanging
// in the rest pose and the feet on the floor (y = 0), facing +Z (the performer's left is +X).
#include <array>
#include <vector>

#include "core/math.h"
#include "motion/bvh_writer.h"

namespace iamatree::motion::synth {

enum class Joint : int {
    Hips,
    Spine,
    Spine1,
    Neck,
    Head,
    LeftShoulder,
    LeftArm,
    LeftForeArm,
    LeftHand,
    RightShoulder,
    RightArm,
    RightForeArm,
    RightHand,
    LeftUpLeg,
    LeftLeg,
    LeftFoot,
    LeftToeBase,
    RightUpLeg,
    RightLeg,
    RightFoot,
    RightToeBase,
    Count
};
inline constexpr int kJointCount = static_cast<int>(Joint::Count);
constexpr int idx(Joint j) { return static_cast<int>(j); }

inline constexpr double kStatureCm = 175.0;
inline constexpr double kHipsHeightCm = 92.5;  // Hips (root) above the floor in the rest pose

// Euler angles in degrees, applied in BVH channel order Zrotation Xrotation Yrotation, i.e. the
// local rotation is R = Rz(z) · Rx(x) · Ry(y). With the rest pose: +x bends a vertical segment
// forward (toward +Z) for the spine and backward for a hanging arm or shank.
struct JointAngles {
    double x = 0.0, y = 0.0, z = 0.0;
};

struct Pose {
    Vec3 root_position{0.0, kHipsHeightCm, 0.0};  // absolute Hips position [cm]
    std::array<JointAngles, kJointCount> angles{};
};

// World positions [cm] of the joints, End Sites and the virtual ground-contact points.
struct WorldPose {
    std::array<Vec3, kJointCount> joint{};
    std::array<Mat3, kJointCount> rotation{};
    Vec3 head_top{0.0}, left_hand_tip{0.0}, right_hand_tip{0.0}, left_toe_tip{0.0},
        right_toe_tip{0.0};
    // Sole points that should touch the floor: heel and ball of each foot, and the toe tips.
    std::array<Vec3, 6> contacts{};
};

// Joints in depth-first pre-order with offsets [cm] and BVH channels (the writer's input).
const std::vector<BvhJointDef>& performer_joints();

// R = Rz · Rx · Ry for angles in degrees.
Mat3 rotation_zxy(const JointAngles& a);

// Forward kinematics: world rotation W_j = W_parent · R_j, position p_j = p_parent + W_parent ·
// offset_j.
void forward_kinematics(const Pose& pose, WorldPose& out);

}  // namespace iamatree::motion::synth
