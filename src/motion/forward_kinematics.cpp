#include "motion/forward_kinematics.h"

#include <cmath>

namespace iamatree::motion {
namespace {

// Elementary rotations for column vectors (glm is column-major: m[col][row]).
Mat3 rotation(BvhChannel axis, double degrees) {
    const double a = degrees * (kPi / 180.0);
    const double c = std::cos(a), s = std::sin(a);
    switch (axis) {
        case BvhChannel::Xrotation:
            return Mat3(1, 0, 0, 0, c, s, 0, -s, c);
        case BvhChannel::Yrotation:
            return Mat3(c, 0, -s, 0, 1, 0, s, 0, c);
        default:
            return Mat3(c, s, 0, -s, c, 0, 0, 0, 1);  // Zrotation
    }
}

bool is_rotation(BvhChannel c) { return c >= BvhChannel::Xrotation; }

struct WorldTransform {
    Mat3 r{1.0};
    Vec3 t{0.0};
};

}  // namespace

Vec3 bvh_local_translation(const BvhFile& bvh, const BvhJoint& j, int frame) {
    Vec3 t = j.offset;
    if (frame < 0) return t;
    const double* v =
        bvh.values.data() + static_cast<std::size_t>(frame) * bvh.channel_count + j.first_channel;
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
        switch (j.channels[c]) {
            case BvhChannel::Xposition:
                t.x = v[c];
                break;
            case BvhChannel::Yposition:
                t.y = v[c];
                break;
            case BvhChannel::Zposition:
                t.z = v[c];
                break;
            default:
                break;
        }
    }
    return t;
}

void bvh_frame_positions(const BvhFile& bvh, int frame, Vec3* out) {
    // Small skeletons: the per-frame transform scratch lives on the stack when it fits.
    constexpr std::size_t kStack = 128;
    WorldTransform stack_buf[kStack];
    std::vector<WorldTransform> heap;
    WorldTransform* world = stack_buf;
    if (bvh.joints.size() > kStack) {
        heap.resize(bvh.joints.size());
        world = heap.data();
    }
    const double* v = frame >= 0
                          ? bvh.values.data() + static_cast<std::size_t>(frame) * bvh.channel_count
                          : nullptr;
    for (std::size_t i = 0; i < bvh.joints.size(); ++i) {
        const BvhJoint& j = bvh.joints[i];
        Vec3 t = j.offset;
        Mat3 r(1.0);
        if (v) {
            const double* jv = v + j.first_channel;
            for (std::size_t c = 0; c < j.channels.size(); ++c) {
                const BvhChannel ch = j.channels[c];
                if (is_rotation(ch)) {
                    r = r * rotation(ch, jv[c]);  // product in channel order
                } else if (ch == BvhChannel::Xposition) {
                    t.x = jv[c];
                } else if (ch == BvhChannel::Yposition) {
                    t.y = jv[c];
                } else {
                    t.z = jv[c];
                }
            }
        }
        if (j.parent < 0) {
            world[i].r = r;
            world[i].t = t;
        } else {
            const WorldTransform& p = world[j.parent];
            world[i].t = p.t + p.r * t;
            world[i].r = p.r * r;
        }
        out[i] = world[i].t;
    }
}

std::vector<Vec3> bvh_world_positions(const BvhFile& bvh) {
    const std::size_t n = bvh.joints.size();
    std::vector<Vec3> out(static_cast<std::size_t>(bvh.frame_count) * n);
    for (int f = 0; f < bvh.frame_count; ++f)
        bvh_frame_positions(bvh, f, out.data() + static_cast<std::size_t>(f) * n);
    return out;
}

}  // namespace iamatree::motion
