#include "descriptors/analysis.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "descriptors/bounding_volume.h"
#include "descriptors/com_offset.h"
#include "descriptors/extensiveness.h"
#include "descriptors/finite_differences.h"
#include "descriptors/flow_effort.h"
#include "descriptors/joint_set.h"
#include "descriptors/lowpass.h"
#include "descriptors/shape_directional.h"
#include "descriptors/space_effort.h"
#include "descriptors/time_effort.h"
#include "descriptors/weight_effort.h"
#include "motion/center_of_mass.h"
#include "motion/resample.h"

namespace iamatree::descriptors {
namespace {

using motion::Role;

void check_options(const AnalysisOptions& o) {
    auto bad = [](const std::string& what) { throw_input_error("", 0, what); };
    if (!(o.rate_hz > 0.0 && o.rate_hz <= 10000.0)) bad("analysis rate must be in (0, 10000] Hz");
    for (double w :
         {o.flow_window_s, o.time_window_s, o.space_window_s, o.weight_window_s, o.shape_block_s})
        if (!(w > 0.0 && w <= 60.0)) bad("descriptor windows must be in (0, 60] s");
}

bool finite(const Vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// gaps = fail: the first NaN among the points the descriptors read is an error.
void fail_on_gap(const motion::Motion& m, const std::vector<int>& used, double rate) {
    for (int k = 0; k < m.frame_count; ++k)
        for (int i : used)
            if (!finite(m.at(k, i))) {
                std::ostringstream s;
                s << "point '" << m.point_names[static_cast<std::size_t>(i)]
                  << "' has a gap at t = " << k / rate << " s (analysis frame " << k
                  << "); fill it upstream or analyse with --gaps skip";
                throw_input_error(m.source, 0, s.str());
            }
}

std::vector<int> roles_present(const motion::Motion& m, std::initializer_list<Role> roles,
                               std::string* missing) {
    std::vector<int> out;
    for (Role r : roles) {
        if (m.has(r))
            out.push_back(m.role(r));
        else if (missing)
            *missing += (missing->empty() ? "" : ", ") + std::string(motion::role_name(r));
    }
    return out;
}

}  // namespace

int window_frames(double seconds, double rate_hz) {
    const long n = std::lround(seconds * rate_hz);
    return n < 1 ? 1 : static_cast<int>(n);
}

std::map<std::string, int> column_windows(const AnalysisOptions& o) {
    return {{"shape_directional", window_frames(o.shape_block_s, o.rate_hz)},
            {"flow_effort", window_frames(o.flow_window_s, o.rate_hz)},
            {"time_effort", window_frames(o.time_window_s, o.rate_hz)},
            {"time_effort_1", 1},
            {"space_effort", window_frames(o.space_window_s, o.rate_hz)},
            {"weight_effort", window_frames(o.weight_window_s, o.rate_hz)}};
}

DescriptorTable analyze_motion(const motion::Motion& input, const AnalysisOptions& o) {
    check_options(o);
    const WindowAlign align = o.window;
    if (input.frame_count < 2 || input.point_count() == 0)
        throw_input_error(input.source, 0,
                          "motion has fewer than 2 frames or no points; nothing to analyse");
    check_duration_limit(input, o.rate_hz, o.max_duration_s);
    // Already at the analysis rate: the spline through the samples returns the samples, so skip it
    // (and the copy, unless the low-pass needs a private one).
    motion::Motion owned;
    const motion::Motion* source = &input;
    if (input.fps != o.rate_hz)
        owned = motion::resample(input, o.rate_hz);
    else if (o.lowpass)
        owned = input;
    if (input.fps != o.rate_hz || o.lowpass) source = &owned;
    const motion::Motion& m = *source;
    const int n = m.frame_count;
    if (n < kMinAnalysisFrames) {
        std::ostringstream s;
        s << "motion is too short to analyse: " << n << " frames at " << o.rate_hz
          << " Hz (need at least " << kMinAnalysisFrames << ")";
        throw_input_error(input.source, 0, s.str());
    }

    // Joint sets (docs/DESCRIPTORS.md spec §0.3, §3.1, §3.6).
    JointSet joints = skeleton_joints(m);
    std::string missing;
    std::vector<int> hands = roles_present(m, {Role::LeftHand, Role::RightHand}, nullptr);
    JointSet hand_set = hands.empty() ? joints : uniform_joints(hands);
    if (hands.empty()) warn(m.source + ": no hand roles; Shape Directional uses all joints");
    std::vector<int> effectors =
        roles_present(m,
                      {Role::LeftHand, Role::RightHand, Role::LeftAnkle, Role::RightAnkle,
                       Role::LeftShoulder, Role::RightShoulder, Role::Head},
                      &missing);
    if (!missing.empty()) warn(m.source + ": Extensiveness without the missing roles " + missing);
    if (effectors.empty()) effectors = joints.index;
    int root = m.has(Role::Pelvis) ? m.role(Role::Pelvis) : m.role(Role::Root);
    if (root < 0) {
        warn(m.source + ": no pelvis role; the CoM offset is taken from the first joint");
        root = joints.index.front();
    }
    const int lhip = m.role(Role::LeftHip), rhip = m.role(Role::RightHip);

    std::vector<int> used = joints.index;
    used.insert(used.end(), effectors.begin(), effectors.end());
    used.insert(used.end(), hand_set.index.begin(), hand_set.index.end());
    used.push_back(root);
    if (lhip >= 0) used.push_back(lhip);
    if (rhip >= 0) used.push_back(rhip);
    if (o.gaps == GapPolicy::Fail) fail_on_gap(m, used, o.rate_hz);

    if (o.lowpass) lowpass_positions(owned.positions, n, m.point_count(), o.rate_hz, o.lowpass_hz);

    // CoM: de Leva segment model, which needs the body roles; the mean of the joints only when
    // chosen (--com markers-mean): a leg-only marker set would otherwise get a CoM at the knees.
    std::vector<Vec3> com;
    std::vector<double> point_weights;
    if (o.weights == JointWeights::Mass) point_weights = motion::point_mass_weights(m);
    if (o.com == ComModel::Body) {
        try {
            com = motion::center_of_mass(m);
        } catch (const Error& e) {
            throw Error(e.kind(), e.loc(),
                        e.message() +
                            "; or choose the partial model explicitly with --com "
                            "markers-mean (the mean of the markers)");
        }
    } else {
        com.assign(static_cast<std::size_t>(n), Vec3(0.0));
        for (int k = 0; k < n; ++k)
            for (int q = 0; q < joints.size(); ++q)
                com[static_cast<std::size_t>(k)] += joints.alpha[q] * m.at(k, joints.index[q]);
    }
    if (o.weights == JointWeights::Mass) reweight(joints, point_weights);

    const SeriesView x{m.positions.data(), n, m.point_count()};
    // Per-thread buffers reused across calls: the v/a/j arrays are ~10 MB for a 30 s capture and
    // first-touch page faults of fresh ones cost more than the descriptors themselves.
    thread_local Kinematics kin;
    central_differences(x, 1.0 / o.rate_hz, kin);

    DescriptorTable t;
    t.rate_hz = o.rate_hz;
    t.window_frames = column_windows(o);
    t.time_s.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) t.time_s[static_cast<std::size_t>(k)] = k / o.rate_hz;
    auto col = [&t](const char* name) -> std::vector<double>& { return t.columns[name]; };

    std::vector<Vec3> offset;
    com_offset(x, com, root, lhip, rhip, offset);
    for (const char* c :
         {"com_x", "com_y", "com_z", "com_offset_x", "com_offset_y", "com_offset_z"})
        col(c).resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        const std::size_t s = static_cast<std::size_t>(k);
        col("com_x")[s] = com[s].x;
        col("com_y")[s] = com[s].y;
        col("com_z")[s] = com[s].z;
        col("com_offset_x")[s] = offset[s].x;
        col("com_offset_y")[s] = offset[s].y;
        col("com_offset_z")[s] = offset[s].z;
    }
    bounding_volume(x, joints, col("bounding_volume"));
    ShapeScratch shape;
    shape_directional(kin, hand_set, window_frames(o.shape_block_s, o.rate_hz), shape,
                      col("shape_directional"));
    std::vector<double> per_frame;
    WindowScratch ws;
    flow_effort(kin, joints, window_frames(o.flow_window_s, o.rate_hz), align, per_frame, ws,
                col("flow_effort"));
    aggregated_acceleration(kin, joints, per_frame);
    time_effort(kin, per_frame, window_frames(o.time_window_s, o.rate_hz), align, ws,
                col("time_effort"));
    time_effort(kin, per_frame, 1, align, ws, col("time_effort_1"));
    SpaceScratch ss;
    space_effort(x, joints, window_frames(o.space_window_s, o.rate_hz), align, ss,
                 col("space_effort"));
    weight_effort(kin, joints, window_frames(o.weight_window_s, o.rate_hz), align, per_frame,
                  col("weight_effort"));
    extensiveness(x, com, effectors, col("extensiveness"));

    // gaps = skip: a frame any descriptor could not compute is a NaN row as a whole.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int k = 0; k < n; ++k) {
        bool gap = false;
        for (const auto& [name, v] : t.columns)
            gap |= !std::isfinite(v[static_cast<std::size_t>(k)]);
        if (gap)
            for (auto& [name, v] : t.columns) v[static_cast<std::size_t>(k)] = nan;
    }
    return t;
}

}  // namespace iamatree::descriptors
