#include "pipeline/performer_animation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>

#include "core/error.h"
#include "core/log.h"
#include "motion/load_motion.h"
#include "motion/resample.h"
#include "pipeline/motion_options.h"

namespace iamatree::pipeline {

using motion::Role;

const std::vector<RoleChain>& stick_figure_chains() {
    static const std::vector<RoleChain> chains = {
        {{}, {Role::Pelvis, Role::Spine, Role::Chest, Role::Neck, Role::Head, Role::HeadTop}},
        {{Role::Chest, Role::Spine, Role::Neck},
         {Role::LeftClavicle, Role::LeftShoulder, Role::LeftElbow, Role::LeftHand,
          Role::LeftHandTip}},
        {{Role::Chest, Role::Spine, Role::Neck},
         {Role::RightClavicle, Role::RightShoulder, Role::RightElbow, Role::RightHand,
          Role::RightHandTip}},
        {{Role::Pelvis, Role::Root},
         {Role::LeftHip, Role::LeftKnee, Role::LeftAnkle, Role::LeftToe, Role::LeftToeTip}},
        {{Role::Pelvis, Role::Root},
         {Role::RightHip, Role::RightKnee, Role::RightAnkle, Role::RightToe, Role::RightToeTip}},
    };
    return chains;
}

std::vector<std::pair<int, int>> stick_figure_bones(const motion::Motion& m) {
    std::vector<std::pair<int, int>> bones;
    std::set<std::pair<int, int>> seen;
    std::set<int> points;
    for (const RoleChain& chain : stick_figure_chains()) {
        int prev = -1;
        for (Role r : chain.attach)
            if (m.has(r)) {
                prev = m.role(r);
                break;
            }
        for (Role r : chain.roles) {
            if (!m.has(r)) continue;
            const int p = m.role(r);
            points.insert(p);
            if (prev >= 0 && prev != p &&
                seen.insert({std::min(prev, p), std::max(prev, p)}).second)
                bones.emplace_back(prev, p);
            prev = p;
        }
    }
    if (points.size() < 2)
        throw_input_error(m.source, 0,
                          "no stick figure can be drawn: fewer than two body roles found "
                          "(expected a skeleton or marker set with pelvis, spine, limbs)");
    return bones;
}

namespace {

// The root's ground projection at the first frame where it is known: the placement's anchor.
Vec3 anchor_of(const motion::Motion& m) {
    int root = m.has(Role::Root) ? m.role(Role::Root) : m.role(Role::Pelvis);
    if (root < 0) root = 0;
    for (int f = 0; f < m.frame_count; ++f) {
        const Vec3& p = m.at(f, root);
        if (std::isfinite(p.x) && std::isfinite(p.y)) return {p.x, p.y, 0.0};
    }
    return Vec3(0.0);
}

}  // namespace

PerformerAnimation PerformerAnimation::load(const std::vector<scene::PerformerSpec>& performers,
                                            double fps) {
    if (!(fps > 0.0 && fps <= 1000.0))
        throw_input_error(SourceLoc{}, "fps must be in (0, 1000], got " + std::to_string(fps));
    PerformerAnimation a;
    a.m_fps = fps;
    for (const scene::PerformerSpec& spec : performers) {
        inform("performer '" + spec.name + "': loading " + spec.motion);
        Figure fig;
        fig.motion = motion::resample(
            motion::load_motion(spec.motion, motion_options(spec.options).load), fps);
        if (fig.motion.frame_count <= 0)
            throw_input_error(spec.motion, 0, "the motion has no frames");
        fig.bones = stick_figure_bones(fig.motion);
        std::set<int> used;
        for (const auto& [p, q] : fig.bones) used.insert({p, q});
        fig.joints.assign(used.begin(), used.end());
        fig.bone_radius = static_cast<float>(spec.bone_radius);
        fig.joint_radius = static_cast<float>(spec.joint_radius);
        // Placement: world = position + Rz(yaw) · scale · (p - anchor).
        const Vec3 anchor = anchor_of(fig.motion);
        const double yaw = spec.yaw_deg * kPi / 180.0, c = std::cos(yaw), s = std::sin(yaw);
        for (Vec3& p : fig.motion.positions) {
            const Vec3 d = (p - anchor) * spec.scale;
            p = spec.position + Vec3(c * d.x - s * d.y, s * d.x + c * d.y, d.z);
        }
        a.m_figures.push_back(std::move(fig));
    }
    return a;
}

int PerformerAnimation::frame_count() const {
    int n = 0;
    for (const Figure& f : m_figures) n = std::max(n, f.motion.frame_count);
    return n;
}

void PerformerAnimation::add_to(scene::FrameGeometry& geometry, int frame) const {
    if (frame < 0) throw_internal_error("negative performer frame " + std::to_string(frame));
    auto finite = [](const Vec3& p) {
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    };
    for (const Figure& fig : m_figures) {
        const int f = std::min(frame, fig.motion.frame_count - 1);  // hold the last pose
        scene::PerformerGeometry g;
        for (const auto& [p, q] : fig.bones) {
            const Vec3 &a = fig.motion.at(f, p), &b = fig.motion.at(f, q);
            if (finite(a) && finite(b)) g.bones.push_back({Vec3f(a), Vec3f(b), fig.bone_radius});
        }
        for (int j : fig.joints) {
            const Vec3& c = fig.motion.at(f, j);
            if (finite(c)) g.joints.push_back({Vec3f(c), fig.joint_radius});
        }
        geometry.performers.push_back(std::move(g));
    }
}

}  // namespace iamatree::pipeline
