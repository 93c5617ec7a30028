#include "motion/bvh_motion.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "motion/forward_kinematics.h"
#include "motion/resample.h"
#include "motion/units.h"

namespace iamatree::motion {
namespace {

std::string lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return s;
}

bool zero_length_end_site(const BvhJoint& j) {
    return j.end_site && glm::length(j.offset) <= 1e-9;
}

// Sum of local bone lengths from `from` up to (not including) ancestor `to`; -1 if `to` is
// not an ancestor.
double chain_length(const BvhFile& bvh, int from, int to) {
    double len = 0.0;
    int i = from;
    while (i >= 0 && i != to) {
        len += glm::length(bvh_local_translation(bvh, bvh.joints[i], 0));
        i = bvh.joints[i].parent;
    }
    return i == to ? len : -1.0;
}

}  // namespace

bool is_dummy_root(const BvhFile& bvh, int joint) {
    const BvhJoint& j = bvh.joints[joint];
    if (j.parent >= 0 || j.end_site) return false;
    int child_joints = 0;
    for (const BvhJoint& k : bvh.joints)
        if (k.parent == joint && !k.end_site) ++child_joints;
    if (child_joints != 1) return false;
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
        const double v0 = bvh.value(0, j.first_channel + static_cast<int>(c));
        for (int f = 1; f < bvh.frame_count; ++f)
            if (bvh.value(f, j.first_channel + static_cast<int>(c)) != v0) return false;
    }
    if (bvh.frame_count >= 2) return true;
    const std::string n = lower(j.name);
    return n == "root" || n == "joint_root" || n == "reference" || n == "world";
}

double bvh_stature_raw(const BvhFile& bvh, const RoleArray& r) {
    auto role = [&](Role x) { return r[static_cast<int>(x)]; };
    const int pelvis = role(Role::Pelvis);
    const int top = role(Role::HeadTop) >= 0 ? role(Role::HeadTop) : role(Role::Head);
    if (pelvis < 0 || top < 0) return 0.0;
    const double upper = chain_length(bvh, top, pelvis);
    double legs = 0.0;
    int n = 0;
    for (Role a : {Role::LeftAnkle, Role::RightAnkle}) {
        if (role(a) < 0) continue;
        const double l = chain_length(bvh, role(a), pelvis);
        if (l > 0) {
            legs += l;
            ++n;
        }
    }
    if (upper <= 0 || n == 0) return 0.0;
    // Covered fraction of stature: all but the ankle height (0.039 H) and, without a head-top
    // End Site, the head joint -> vertex distance (0.066 H).
    const double covered = 1.0 - 0.039 - (role(Role::HeadTop) >= 0 ? 0.0 : 0.066);
    return (upper + legs / n) / covered;
}

Motion bvh_to_motion(const BvhFile& bvh, const LoadOptions& options) {
    const int nj = static_cast<int>(bvh.joints.size());
    const AxisMap axes = axis_map(options.up_axis.empty() ? "y" : options.up_axis, bvh.source);

    // Body points: not dummy roots, not zero-length End Sites.
    std::vector<SkeletonNode> nodes(nj);
    for (int i = 0; i < nj; ++i) {
        const BvhJoint& j = bvh.joints[i];
        nodes[i].name = j.name;
        nodes[i].parent = j.parent;
        nodes[i].end_site = j.end_site;
        nodes[i].is_point = !zero_length_end_site(j) && !is_dummy_root(bvh, i);
    }
    std::vector<Vec3> raw = bvh_world_positions(bvh);
    // Frame-0 pose in the project axes (scale does not matter for left/right).
    std::vector<Vec3> pose0(nj);
    for (int i = 0; i < nj; ++i) pose0[i] = axes.apply(raw[i]);
    RoleArray node_roles = map_roles(nodes, pose0);
    if (!options.roles_file.empty()) apply_role_overrides(options.roles_file, nodes, node_roles);

    Motion m;
    m.source = bvh.source;
    m.format = "bvh";
    m.fps = 1.0 / snap_frame_time(bvh.frame_time_s);
    m.frame_count = bvh.frame_count;
    m.up_axis_in = options.up_axis.empty() ? "y" : lower(options.up_axis);

    const double stature_raw = bvh_stature_raw(bvh, node_roles);
    double raw_height = stature_raw;
    if (raw_height <= 0.0) {
        // No usable roles: a robust pose-based estimate, the 95th percentile over frames of
        // the vertical extent of the points.
        std::vector<double> extent;
        extent.reserve(bvh.frame_count);
        for (int f = 0; f < bvh.frame_count; ++f) {
            double lo = 1e300, hi = -1e300;
            for (int i = 0; i < nj; ++i) {
                if (!nodes[i].is_point) continue;
                const double z = axes.apply(raw[static_cast<std::size_t>(f) * nj + i]).z;
                lo = std::min(lo, z);
                hi = std::max(hi, z);
            }
            if (hi >= lo) extent.push_back(hi - lo);
        }
        if (!extent.empty()) {
            const std::size_t k = extent.size() * 95 / 100;
            std::nth_element(extent.begin(), extent.begin() + std::min(k, extent.size() - 1), extent.end());
            raw_height = extent[std::min(k, extent.size() - 1)];
        }
    }
    m.units_in = options.units.empty() ? infer_units_from_stature(raw_height) : options.units;
    const double scale = metres_per_unit(m.units_in, bvh.source);
    m.stature_m = raw_height * scale;

    std::vector<int> point_of(nj, -1);
    for (int i = 0; i < nj; ++i)
        if (nodes[i].is_point) {
            point_of[i] = m.point_count();
            m.point_names.push_back(bvh.joints[i].name);
        }
    if (m.point_names.empty()) throw_input_error(bvh.source, 0, "the hierarchy has no body points");
    const int np = m.point_count();
    m.positions.resize(static_cast<std::size_t>(bvh.frame_count) * np);
    for (int f = 0; f < bvh.frame_count; ++f)
        for (int i = 0; i < nj; ++i)
            if (point_of[i] >= 0) {
                const Vec3 p = axes.apply(raw[static_cast<std::size_t>(f) * nj + i]) * scale;
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                    throw_input_error(bvh.source, 0, "forward kinematics overflowed at frame " + std::to_string(f));
                m.positions[static_cast<std::size_t>(f) * np + point_of[i]] = p;
            }
    for (int r = 0; r < kRoleCount; ++r) m.roles[r] = node_roles[r] >= 0 ? point_of[node_roles[r]] : -1;
    return m;
}

Motion load_bvh_motion(const std::string& path, const LoadOptions& options) {
    return bvh_to_motion(read_bvh_file(path), options);
}

}  // namespace iamatree::motion
