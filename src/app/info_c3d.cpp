// The C3D part of `iamatree info`: what the file stores and what the reader made of it.
#include "app/info_c3d.h"

#include <cmath>

#include "core/log.h"
#include "motion/c3d_motion.h"

namespace iamatree::app {

nlohmann::json c3d_info(const std::string& path, const motion::LoadOptions& options) {
    const motion::C3dFile f = motion::read_c3d(path);
    motion::C3dLoadReport rep;
    const motion::Motion m = motion::c3d_to_motion(f, options, &rep);

    nlohmann::json j;
    j["format"] = "c3d";
    j["processor"] = std::string(motion::processor_name(f.processor));
    j["storage"] = f.float_storage ? "float" : "int16";
    j["points"] = f.point_count;
    j["labels"] = f.labels;
    j["fps"] = f.rate_hz;
    j["frames"] = f.frame_count;
    j["first_frame"] = f.first_frame;
    j["duration_s"] = m.duration_s();
    j["units_in"] = m.units_in;
    j["up_axis_in"] = m.up_axis_in;
    j["x_screen"] = f.x_screen;
    j["y_screen"] = f.y_screen;
    j["analog"] = {{"channels", f.analog_channels},
                   {"rate", f.analog_rate_hz},
                   {"samples_per_frame", f.analog_samples_per_frame}};

    nlohmann::json gaps = nlohmann::json::object();
    for (const auto& g : rep.gaps) {
        gaps[m.point_names[g.point]] = {{"count", g.count},
                                        {"longest_frames", g.longest_frames},
                                        {"longest_s", g.longest_frames / f.rate_hz},
                                        {"missing_frames", g.missing_frames}};
    }
    j["gaps"] = gaps;
    j["gap_fill"] = {{"max_frames", rep.max_gap_frames},
                     {"max_s", options.gap_fill_s},
                     {"filled_samples", rep.filled_samples}};

    if (rep.markerset.empty()) {
        j["markerset"] = nullptr;
    } else {
        j["markerset"] = rep.markerset;
        j["markerset_source"] = rep.markerset_source;
        // roles: role -> point name (as for BVH); role_markers: the labels averaged into it.
        nlohmann::json roles = nlohmann::json::object();
        for (int r = 0; r < motion::kRoleCount; ++r)
            if (m.roles[r] >= 0)
                roles[std::string(motion::role_name(static_cast<motion::Role>(r)))] =
                    m.point_names[m.roles[r]];
        j["roles"] = roles;
        nlohmann::json markers = nlohmann::json::object();
        for (const auto& r : rep.roles) markers[std::string(motion::role_name(r.role))] = r.markers;
        j["role_markers"] = markers;
    }
    nlohmann::json missing = nlohmann::json::array();
    for (auto r : rep.missing_roles) missing.push_back(std::string(motion::role_name(r)));
    j["missing_roles"] = missing;
    if (m.stature_m > 0.0) j["stature_m"] = std::round(m.stature_m * 1e4) / 1e4;

    nlohmann::json notes = nlohmann::json::array();
    for (const auto& n : f.label_notes) notes.push_back(n);
    for (const auto& n : f.notes) notes.push_back(n);
    j["notes"] = notes;
    return j;
}

}  // namespace iamatree::app
