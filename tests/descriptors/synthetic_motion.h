#pragma once
// Synthetic motions built in code for the descriptor tests and benchmark: a 22-point stick figure
// with every role the CoM model needs, moving by smooth analytic functions of time.
#include <cmath>
#include <string>
#include <vector>

#include "motion/motion.h"

namespace iamatree::test {

// Single-point motions: x(t) for t = k / fps.
template <class F>
motion::Motion point_motion(F&& f, int frames, double fps, int points = 1) {
    motion::Motion m;
    m.source = "synthetic";
    m.format = "synthetic";
    m.fps = fps;
    m.frame_count = frames;
    for (int i = 0; i < points; ++i) m.point_names.push_back("p" + std::to_string(i));
    m.positions.resize(static_cast<std::size_t>(frames) * points);
    for (int k = 0; k < frames; ++k)
        for (int i = 0; i < points; ++i) m.at(k, i) = f(k / fps, i);
    return m;
}

// A 22-joint standing figure (Z up, facing -Y, left = +X) whose arms wave, torso sways and which
// walks slowly along +X while turning. `energy` scales the movement amplitude and frequency.
inline motion::Motion stick_figure(int frames, double fps, double energy = 1.0,
                                   double yaw_rate = 0.3) {
    using motion::Role;
    struct J {
        const char* name;
        Role role;
        Vec3 rest;
    };
    static const J joints[] = {
        {"Hips", Role::Pelvis, {0, 0, 0.95}},
        {"Spine", Role::Spine, {0, 0, 1.10}},
        {"Chest", Role::Chest, {0, 0, 1.25}},
        {"Neck", Role::Neck, {0, 0, 1.45}},
        {"Head", Role::Head, {0, 0, 1.55}},
        {"Shoulder_L", Role::LeftClavicle, {0.05, 0, 1.40}},
        {"UpperArm_L", Role::LeftShoulder, {0.18, 0, 1.40}},
        {"LowerArm_L", Role::LeftElbow, {0.42, 0, 1.40}},
        {"Hand_L", Role::LeftHand, {0.64, 0, 1.40}},
        {"Shoulder_R", Role::RightClavicle, {-0.05, 0, 1.40}},
        {"UpperArm_R", Role::RightShoulder, {-0.18, 0, 1.40}},
        {"LowerArm_R", Role::RightElbow, {-0.42, 0, 1.40}},
        {"Hand_R", Role::RightHand, {-0.64, 0, 1.40}},
        {"UpperLeg_L", Role::LeftHip, {0.09, 0, 0.93}},
        {"LowerLeg_L", Role::LeftKnee, {0.09, 0, 0.52}},
        {"Foot_L", Role::LeftAnkle, {0.09, 0, 0.10}},
        {"Toes_L", Role::LeftToe, {0.09, -0.12, 0.02}},
        {"UpperLeg_R", Role::RightHip, {-0.09, 0, 0.93}},
        {"LowerLeg_R", Role::RightKnee, {-0.09, 0, 0.52}},
        {"Foot_R", Role::RightAnkle, {-0.09, 0, 0.10}},
        {"Toes_R", Role::RightToe, {-0.09, -0.12, 0.02}},
        {"Spine2", Role::Count, {0, 0, 1.35}},
    };
    motion::Motion m;
    m.source = "stick_figure";
    m.format = "synthetic";
    m.fps = fps;
    m.frame_count = frames;
    const int p = static_cast<int>(sizeof joints / sizeof joints[0]);
    for (int i = 0; i < p; ++i) {
        m.point_names.push_back(joints[i].name);
        if (joints[i].role != Role::Count) m.roles[static_cast<int>(joints[i].role)] = i;
    }
    m.positions.resize(static_cast<std::size_t>(frames) * p);
    for (int k = 0; k < frames; ++k) {
        const double t = k / fps, w = 2.0 * kPi * 0.7 * energy;
        const double yaw = yaw_rate * t, c = std::cos(yaw), s = std::sin(yaw);
        const Vec3 root(0.2 * t, 0.05 * std::sin(0.9 * t), 0.0);
        for (int i = 0; i < p; ++i) {
            Vec3 q = joints[i].rest;
            const bool arm = i >= 6 && i <= 12 && i != 9;
            const double side = q.x > 0 ? 1.0 : -1.0;
            if (arm) {  // arms swing up/down and forward/back around the shoulders
                const double r = std::abs(q.x) - 0.18;
                const double phi = 0.6 * energy * std::sin(w * t + side),
                             psi = 0.4 * energy * std::sin(0.5 * w * t);
                q = Vec3(side * (0.18 + r * std::cos(phi)), -r * std::sin(psi),
                         1.40 + r * std::sin(phi));
            }
            if (q.z > 1.0)
                q.y += 0.05 * energy * std::sin(0.8 * w * t) * (q.z - 1.0);  // torso sway
            m.at(k, i) = Vec3(c * q.x - s * q.y, s * q.x + c * q.y, q.z) + root;
        }
    }
    m.units_in = "m";
    m.up_axis_in = "z";
    m.stature_m = 1.65;
    return m;
}

}  // namespace iamatree::test
