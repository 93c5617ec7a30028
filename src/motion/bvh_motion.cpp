#include "motion/bvh_motion.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/strings.h"
#include "motion/forward_kinematics.h"
#include "motion/resample.h"
#include "motion/units.h"

namespace iamatree::motion {
namespace {

bool zero_length_end_site(const BvhJoint& j) { return j.end_site && glm::length(j.offset) <= 1e-9; }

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
    auto child_joints_of = [&](int parent) {
        std::vector<int> out;
        for (int k = 0; k < static_cast<int>(bvh.joints.size()); ++k)
            if (bvh.joints[k].parent == parent && !bvh.joints[k].end_site) out.push_back(k);
        return out;
    };
    const std::vector<int> children = child_joints_of(joint);
    if (children.size() != 1) return false;
    const std::string n = lower(j.name);
    // Not a body segment whatever its channels: a root above the joint where the legs and the
    // spine part (so that child is the pelvis), unless the root itself is named as the pelvis.
    // Its translation (the forward travel of some captures) still reaches every joint through
    // forward kinematics; it only leaves the descriptors' joint set.
    const bool pelvis_name =
        n.find("hip") != std::string::npos || n.find("pelvis") != std::string::npos;
    if (!pelvis_name && child_joints_of(children.front()).size() >= 2) return true;
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
        const double v0 = bvh.value(0, j.first_channel + static_cast<int>(c));
        for (int f = 1; f < bvh.frame_count; ++f)
            if (bvh.value(f, j.first_channel + static_cast<int>(c)) != v0) return false;
    }
    if (bvh.frame_count >= 2) return true;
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
    const std::string up = options.up_axis ? std::string(enum_name(*options.up_axis)) : "y";
    const AxisMap axes = axis_map(up, bvh.source);

    // Body points: not dummy roots, not zero-length End Sites.
    std::vector<SkeletonNode> nodes(nj);
    for (int i = 0; i < nj; ++i) {
        const BvhJoint& j = bvh.joints[i];
        nodes[i].name = j.name;
        nodes[i].parent = j.parent;
        nodes[i].end_site = j.end_site;
        nodes[i].is_point = !zero_length_end_site(j) && !is_dummy_root(bvh, i);
    }
    // Frame-0 pose in the project axes (scale does not matter for left/right).
    std::vector<Vec3> frame(nj);
    bvh_frame_positions(bvh, 0, frame.data());
    std::vector<Vec3> pose0(nj);
    for (int i = 0; i < nj; ++i) pose0[i] = axes.apply(frame[i]);
    RoleArray node_roles = map_roles(nodes, pose0);
    if (!options.roles_file.empty()) apply_role_overrides(options.roles_file, nodes, node_roles);

    Motion m;
    m.source = bvh.source;
    m.format = "bvh";
    m.fps = 1.0 / snap_frame_time(bvh.frame_time_s);
    if (std::abs(m.fps - std::round(m.fps)) <= 1e-9 * m.fps)
        m.fps = std::round(m.fps);  // 30, not 30.000000000000004
    m.frame_count = bvh.frame_count;
    m.up_axis_in = up;

    std::vector<int> point_of(nj, -1);
    for (int i = 0; i < nj; ++i)
        if (nodes[i].is_point) {
            point_of[i] = m.point_count();
            m.point_names.push_back(bvh.joints[i].name);
        }
    if (m.point_names.empty()) throw_input_error(bvh.source, 0, "the hierarchy has no body points");
    const int np = m.point_count();
    // Memory guard for hierarchies with many channel-less joints (positions are 24 B each).
    if (static_cast<double>(bvh.frame_count) * np > kMaxPointFrames)
        throw_input_error(bvh.source, 0,
                          "motion too large: " + std::to_string(bvh.frame_count) + " frames x " +
                              std::to_string(np) + " points (limit " +
                              std::to_string(static_cast<long long>(kMaxPointFrames)) +
                              " point-frames)");
    // World positions in file units, project axes; scaled once the unit is known.
    m.positions.resize(static_cast<std::size_t>(bvh.frame_count) * np);
    for (int f = 0; f < bvh.frame_count; ++f) {
        bvh_frame_positions(bvh, f, frame.data());
        for (int i = 0; i < nj; ++i)
            if (point_of[i] >= 0) {
                const Vec3 p = axes.apply(frame[i]);
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
                    std::abs(p.x) + std::abs(p.y) + std::abs(p.z) > 1e12)
                    throw_input_error(bvh.source, 0,
                                      "forward kinematics overflowed at frame " +
                                          std::to_string(f) +
                                          " (implausible OFFSET or position values)");
                m.positions[static_cast<std::size_t>(f) * np + point_of[i]] = p;
            }
    }

    const double stature_raw = bvh_stature_raw(bvh, node_roles);
    double raw_height = stature_raw;
    if (raw_height <= 0.0) {
        // No usable roles: a robust pose-based estimate, the 95th percentile over frames of
        // the vertical extent of the points.
        std::vector<double> extent;
        extent.reserve(bvh.frame_count);
        for (int f = 0; f < bvh.frame_count; ++f) {
            double lo = 1e300, hi = -1e300;
            for (int p = 0; p < np; ++p) {
                lo = std::min(lo, m.at(f, p).z);
                hi = std::max(hi, m.at(f, p).z);
            }
            extent.push_back(hi - lo);
        }
        const std::size_t k = std::min(extent.size() * 95 / 100, extent.size() - 1);
        std::nth_element(extent.begin(), extent.begin() + static_cast<std::ptrdiff_t>(k),
                         extent.end());
        raw_height = extent[k];
    }
    m.units_in = options.units ? std::string(enum_name(*options.units))
                               : infer_units_from_stature(raw_height);
    const double scale = metres_per_unit(m.units_in, bvh.source);
    m.stature_m = raw_height * scale;
    for (Vec3& p : m.positions) p *= scale;
    for (int r = 0; r < kRoleCount; ++r)
        m.roles[r] = node_roles[r] >= 0 ? point_of[node_roles[r]] : -1;
    return m;
}

Motion load_bvh_motion(const std::string& path, const LoadOptions& options) {
    return bvh_to_motion(read_bvh_file(path), options);
}

}  // namespace iamatree::motion
