#include "motion/synth/skeleton.h"

#include <cmath>

namespace iamatree::motion::synth {
namespace {

using C = BvhChannel;
const std::vector<BvhChannel> kRootChannels{C::Xposition, C::Yposition, C::Zposition,
                                            C::Zrotation, C::Xrotation, C::Yrotation};
const std::vector<BvhChannel> kJointChannels{C::Zrotation, C::Xrotation, C::Yrotation};

// Proportions for a 175 cm adult (segment lengths near Drillis & Contini's fractions of
// stature): hip joints 89.5 cm, shoulder joints 139.5 cm, head top 175 cm above the floor.
const Vec3 kHeadTop{0.0, 23.0, 1.0};   // Head -> vertex: 152 + 23 = 175 cm
const Vec3 kHandTip{0.0, -18.0, 0.0};  // wrist -> finger tips
const Vec3 kToeTip{0.0, -1.5, 6.0};    // ball of the foot -> toe tip, on the floor
const Vec3 kHeel{0.0, -7.5, -4.0};     // ankle -> heel sole point (in the foot frame)
const Vec3 kBall{0.0, -1.5, 0.0};      // toe joint -> sole under it

std::vector<BvhJointDef> make_joints() {
    auto j = [](const char* name, Joint parent, Vec3 offset) {
        return BvhJointDef{name, idx(parent), offset, kJointChannels, std::nullopt};
    };
    std::vector<BvhJointDef> v;
    v.push_back({"Hips", -1, Vec3{0.0, kHipsHeightCm, 0.0}, kRootChannels, std::nullopt});
    v.push_back(j("Spine", Joint::Hips, {0.0, 10.0, -1.0}));
    v.push_back(j("Spine1", Joint::Spine, {0.0, 16.0, 0.0}));
    v.push_back(j("Neck", Joint::Spine1, {0.0, 24.5, 0.0}));
    v.push_back(j("Head", Joint::Neck, {0.0, 9.0, 1.5}));
    v.back().end_site = kHeadTop;
    for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1.0 : -1.0;  // left = +X
        const char* p = side == 0 ? "Left" : "Right";
        const Joint clav = side == 0 ? Joint::LeftShoulder : Joint::RightShoulder;
        const Joint arm = side == 0 ? Joint::LeftArm : Joint::RightArm;
        const Joint fore = side == 0 ? Joint::LeftForeArm : Joint::RightForeArm;
        v.push_back(j((std::string(p) + "Shoulder").c_str(), Joint::Spine1, {3.0 * s, 21.0, 0.0}));
        v.push_back(j((std::string(p) + "Arm").c_str(), clav, {15.0 * s, 0.0, -0.5}));
        v.push_back(j((std::string(p) + "ForeArm").c_str(), arm, {0.0, -30.0, 0.0}));
        v.push_back(j((std::string(p) + "Hand").c_str(), fore, {0.0, -25.5, 0.0}));
        v.back().end_site = kHandTip;
    }
    for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1.0 : -1.0;
        const char* p = side == 0 ? "Left" : "Right";
        const Joint up = side == 0 ? Joint::LeftUpLeg : Joint::RightUpLeg;
        const Joint leg = side == 0 ? Joint::LeftLeg : Joint::RightLeg;
        const Joint foot = side == 0 ? Joint::LeftFoot : Joint::RightFoot;
        v.push_back(j((std::string(p) + "UpLeg").c_str(), Joint::Hips, {9.0 * s, -3.0, 0.0}));
        v.push_back(j((std::string(p) + "Leg").c_str(), up, {0.0, -41.0, 0.0}));
        v.push_back(j((std::string(p) + "Foot").c_str(), leg, {0.0, -41.0, 0.0}));
        v.push_back(j((std::string(p) + "ToeBase").c_str(), foot, {0.0, -6.0, 12.0}));
        v.back().end_site = kToeTip;
    }
    return v;
}

// glm matrices are column-major; build from rows for readability.
Mat3 from_rows(double a, double b, double c, double d, double e, double f, double g, double h,
               double i) {
    return Mat3(a, d, g, b, e, h, c, f, i);
}

}  // namespace

const std::vector<BvhJointDef>& performer_joints() {
    static const std::vector<BvhJointDef> joints = make_joints();
    return joints;
}

Mat3 rotation_zxy(const JointAngles& a) {
    const double k = kPi / 180.0;
    const double cx = std::cos(a.x * k), sx = std::sin(a.x * k);
    const double cy = std::cos(a.y * k), sy = std::sin(a.y * k);
    const double cz = std::cos(a.z * k), sz = std::sin(a.z * k);
    const Mat3 rz = from_rows(cz, -sz, 0, sz, cz, 0, 0, 0, 1);
    const Mat3 rx = from_rows(1, 0, 0, 0, cx, -sx, 0, sx, cx);
    const Mat3 ry = from_rows(cy, 0, sy, 0, 1, 0, -sy, 0, cy);
    return rz * rx * ry;
}

void forward_kinematics(const Pose& pose, WorldPose& out) {
    const auto& joints = performer_joints();
    for (int i = 0; i < kJointCount; ++i) {
        const Mat3 local = rotation_zxy(pose.angles[i]);
        if (i == 0) {
            out.joint[0] = pose.root_position;
            out.rotation[0] = local;
        } else {
            const int p = joints[i].parent;
            out.joint[i] = out.joint[p] + out.rotation[p] * joints[i].offset;
            out.rotation[i] = out.rotation[p] * local;
        }
    }
    auto at = [&out](Joint j, const Vec3& offset) {
        return out.joint[idx(j)] + out.rotation[idx(j)] * offset;
    };
    out.head_top = at(Joint::Head, kHeadTop);
    out.left_hand_tip = at(Joint::LeftHand, kHandTip);
    out.right_hand_tip = at(Joint::RightHand, kHandTip);
    out.left_toe_tip = at(Joint::LeftToeBase, kToeTip);
    out.right_toe_tip = at(Joint::RightToeBase, kToeTip);
    out.contacts = {at(Joint::LeftFoot, kHeel),
                    at(Joint::RightFoot, kHeel),
                    at(Joint::LeftToeBase, kBall),
                    at(Joint::RightToeBase, kBall),
                    out.left_toe_tip,
                    out.right_toe_tip};
}

}  // namespace iamatree::motion::synth
