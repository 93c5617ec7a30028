#include "motion/c3d_motion.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "core/input_file.h"
#include "core/log.h"
#include "core/strings.h"
#include "motion/marker_set.h"

namespace iamatree::motion {
namespace {

// Metres per file unit: the --units option wins, else POINT:UNITS, else millimetres.
double metres_per_unit(const C3dFile& f, const LoadOptions& o, std::string& units_in) {
    if (o.units == LengthUnit::Cmu)
        throw_input_error(SourceLoc{}, "--units cmu is a BVH unit (expected mm, cm, m or in)");
    const std::string u = o.units ? std::string(enum_name(*o.units)) : lower(f.units);
    units_in = u;
    if (u == "mm" || u == "millimeters" || u == "millimetres") return 0.001;
    if (u == "cm" || u == "centimeters" || u == "centimetres") return 0.01;
    if (u == "m" || u == "meters" || u == "metres") return 1.0;
    if (u == "in" || u == "inch" || u == "inches") return 0.0254;
    if (!u.empty())
        warn(f.name + ": POINT:UNITS '" + f.units + "' is not mm/cm/m/in; assuming millimetres");
    units_in = "mm";
    return 0.001;
}

// Z-up conversion of one point: "z" keeps it; "y" (x,y,z)->(x,-z,y) as for BVH; "x" cycles
// (x,y,z)->(y,z,x). All are proper rotations (right-handedness kept).
Vec3 to_z_up(const Vec3& p, char up) {
    if (up == 'y') return {p.x, -p.z, p.y};
    if (up == 'x') return {p.y, p.z, p.x};
    return p;
}

MarkerSetMatch select_marker_set(const C3dFile& f, const LoadOptions& o,
                                 std::vector<MarkerSet>& owned) {
    const auto& builtin = builtin_marker_sets();
    if (o.markerset == "none") return {};
    if (o.markerset.empty()) {
        MarkerSetMatch m = choose_marker_set(builtin, f.labels);
        if (!m.set) {
            if (f.point_count > 0)
                warn(f.name +
                     ": no marker set matches the labels; no body roles assigned (missing: " +
                     role_list(required_roles()) + "; give --markerset FILE)");
        } else if (!m.complete()) {
            warn(f.name + ": no marker set supplies every required role; best match '" +
                 m.set->name + "' is missing: " + role_list(m.missing_required));
        }
        return m;
    }
    const MarkerSet* set = nullptr;
    for (const auto& s : builtin)
        if (lower(s.name) == lower(o.markerset)) set = &s;
    if (!set) {
        std::error_code ec;
        require_regular_file(o.markerset);
        if (!std::filesystem::is_regular_file(o.markerset, ec)) {
            std::string names;
            for (const auto& s : builtin) names += (names.empty() ? "" : ", ") + s.name;
            throw_input_error(SourceLoc{}, "--markerset '" + o.markerset +
                                               "': no such marker set (expected one of " + names +
                                               ", none, or a .toml file)");
        }
        owned.push_back(load_marker_set_file(o.markerset));
        set = &owned.back();
    }
    MarkerSetMatch m = match_marker_set(*set, f.labels);
    if (m.roles.empty())
        throw_input_error(SourceLoc{f.name, 0, -1},
                          "marker set '" + set->name +
                              "' matches none of the labels (missing roles: " +
                              role_list(m.missing_required) + ")");
    if (!m.complete())
        warn(f.name + ": marker set '" + set->name +
             "' is missing required roles: " + role_list(m.missing_required));
    return m;
}

double median(std::vector<double>& v) {
    if (v.empty()) return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

}  // namespace

Motion c3d_to_motion(const C3dFile& f, const LoadOptions& o, C3dLoadReport* report) {
    C3dLoadReport local;
    C3dLoadReport& rep = report ? *report : local;
    Motion m;
    m.source = f.name;
    m.format = "c3d";
    m.fps = f.rate_hz;
    m.frame_count = f.frame_count;
    rep.metres_per_unit = metres_per_unit(f, o, m.units_in);
    m.up_axis_in = o.up_axis ? std::string(enum_name(*o.up_axis)) : "z";
    const char up_c = m.up_axis_in[0];

    std::vector<MarkerSet> owned;
    owned.reserve(1);
    const MarkerSetMatch match = select_marker_set(f, o, owned);

    const int raw = f.point_count;
    const int frames = f.frame_count;
    const int total = raw + static_cast<int>(match.roles.size());
    m.point_names = f.labels;
    for (const auto& rm : match.roles) {
        std::string name(role_name(rm.role));
        while (std::find(m.point_names.begin(), m.point_names.end(), name) != m.point_names.end())
            name += "*";
        m.point_names.push_back(name);
    }
    m.positions.assign(static_cast<std::size_t>(frames) * total,
                       Vec3(std::numeric_limits<double>::quiet_NaN()));
    const double k = rep.metres_per_unit;
    for (int fr = 0; fr < frames; ++fr)
        for (int p = 0; p < raw; ++p) {
            const float* s = &f.xyz[3 * (static_cast<std::size_t>(fr) * raw + p)];
            m.positions[static_cast<std::size_t>(fr) * total + p] =
                to_z_up(Vec3(s[0], s[1], s[2]) * k, up_c);
        }

    // Gaps of the raw markers first, so role points are built from filled trajectories.
    rep.max_gap_frames =
        o.gap_fill_s > 0.0 && std::isfinite(o.gap_fill_s)
            ? static_cast<int>(std::floor(std::min(o.gap_fill_s * m.fps, 1e9) + 1e-9))
            : 0;
    rep.filled_samples = fill_gaps(m.positions, frames, total, rep.max_gap_frames);

    // Role points: weighted mean of the valid markers (all markers for affine combinations).
    for (std::size_t r = 0; r < match.roles.size(); ++r) {
        const auto& rm = match.roles[r];
        const int idx = raw + static_cast<int>(r);
        for (int fr = 0; fr < frames; ++fr) {
            const Vec3* row = &m.positions[static_cast<std::size_t>(fr) * total];
            Vec3 sum(0.0);
            double wsum = 0.0;
            bool any_missing = false;
            for (std::size_t t = 0; t < rm.markers.size(); ++t) {
                const Vec3& q = row[rm.markers[t]];
                if (std::isnan(q.x)) {
                    any_missing = true;
                    continue;
                }
                sum += rm.weights[t] * q;
                wsum += rm.weights[t];
            }
            if ((rm.affine && any_missing) || !(std::fabs(wsum) > 1e-12)) continue;  // stays NaN
            m.positions[static_cast<std::size_t>(fr) * total + idx] = sum / wsum;
        }
        m.roles[static_cast<int>(rm.role)] = idx;
        C3dLoadReport::RoleMarkers used{rm.role, {}};
        for (int mi : rm.markers) used.markers.push_back(f.labels[mi]);
        rep.roles.push_back(std::move(used));
    }
    if (!m.has(Role::Root) && m.has(Role::Pelvis))
        m.roles[static_cast<int>(Role::Root)] = m.role(Role::Pelvis);

    if (match.set) {
        rep.markerset = match.set->name;
        rep.markerset_source = match.set->source;
        rep.markerset_complete = match.complete();
        rep.missing_roles = match.missing_required;
    } else {
        rep.missing_roles = required_roles();
    }
    rep.gaps = gap_stats(m.positions, frames, total);

    // Stature: median over frames of head top height above the lowest marker (the floor).
    if (m.has(Role::HeadTop) && raw > 0) {
        std::vector<double> h;
        h.reserve(static_cast<std::size_t>(frames));
        for (int fr = 0; fr < frames; ++fr) {
            const double top = m.at(fr, m.role(Role::HeadTop)).z;
            double floor_z = std::numeric_limits<double>::infinity();
            for (int p = 0; p < raw; ++p) {
                const double z = m.at(fr, p).z;
                if (!std::isnan(z)) floor_z = std::min(floor_z, z);
            }
            if (std::isfinite(top) && std::isfinite(floor_z)) h.push_back(top - floor_z);
        }
        const double s = median(h);
        if (s > 0.5 && s < 2.6) m.stature_m = s;
    }
    return m;
}

Motion load_c3d_motion(const std::string& path, const LoadOptions& options) {
    const C3dFile f = read_c3d(path);
    for (const auto& n : f.label_notes) warn(path + ": " + n);
    for (const auto& n : f.header_conflicts) warn(path + ": " + n);
    return c3d_to_motion(f, options);
}

}  // namespace iamatree::motion
