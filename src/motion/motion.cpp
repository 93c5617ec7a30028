#include "motion/motion.h"

namespace iamatree::motion {
namespace {
constexpr std::array<std::string_view, kRoleCount> kRoleNames = {
    "root",           "pelvis",         "spine",         "chest",          "neck",
    "head",           "head_top",       "left_clavicle", "right_clavicle", "left_shoulder",
    "right_shoulder", "left_elbow",     "right_elbow",   "left_hand",      "right_hand",
    "left_hand_tip",  "right_hand_tip", "left_hip",      "right_hip",      "left_knee",
    "right_knee",     "left_ankle",     "right_ankle",   "left_toe",       "right_toe",
    "left_toe_tip",   "right_toe_tip"};
}  // namespace

std::string_view role_name(Role role) { return kRoleNames[static_cast<int>(role)]; }

std::optional<Role> role_from_name(std::string_view name) {
    for (int i = 0; i < kRoleCount; ++i)
        if (kRoleNames[i] == name) return static_cast<Role>(i);
    return std::nullopt;
}

int Motion::find_point(std::string_view name) const {
    for (int i = 0; i < point_count(); ++i)
        if (point_names[i] == name) return i;
    return -1;
}

}  // namespace iamatree::motion
