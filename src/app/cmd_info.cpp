// `iamatree info MOTION`: what a motion file holds and what the reader made of it, as JSON on
// stdout (format, frames, fps, duration, hierarchy joints, body points, roles, units, up axis,
// stature; with --pose F the world positions of frame F in metres, Z up, and the CoM).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.h"
#include "app/descriptor_cli.h"
#include "app/info_c3d.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/log.h"
#include "motion/bvh_motion.h"
#include "motion/center_of_mass.h"
#include "motion/load_motion.h"

namespace iamatree::app {
namespace {

struct InfoArgs {
    std::string path;
    int pose = 0;
    CLI::Option* pose_option = nullptr;  // given when count() > 0
    motion::LoadOptions load;
    bool has_pose() const { return pose_option && pose_option->count() > 0; }
};

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return ext;
}

// Micrometre rounding keeps the JSON readable; NaN (a gap) becomes null.
nlohmann::json vec_json(const Vec3& v) {
    auto r = [](double x) -> nlohmann::json {
        if (!std::isfinite(x)) return nullptr;
        return std::round(x * 1e6) / 1e6 + 0.0;  // + 0.0: no "-0.0"
    };
    return nlohmann::json::array({r(v.x), r(v.y), r(v.z)});
}

nlohmann::json roles_json(const motion::Motion& m) {
    nlohmann::json roles = nlohmann::json::object();
    for (int r = 0; r < motion::kRoleCount; ++r)
        if (m.roles[r] >= 0)
            roles[std::string(motion::role_name(static_cast<motion::Role>(r)))] =
                m.point_names[m.roles[r]];
    return roles;
}

void add_pose(nlohmann::json& j, const motion::Motion& m, int frame) {
    if (frame < 0 || frame >= m.frame_count)
        throw_input_error(m.source, 0,
                          "--pose " + std::to_string(frame) +
                              " is out of range (the motion has frames 0.." +
                              std::to_string(m.frame_count - 1) + ")");
    nlohmann::json pose = nlohmann::json::object();
    for (int p = 0; p < m.point_count(); ++p) pose[m.point_names[p]] = vec_json(m.at(frame, p));
    j["pose_frame"] = frame;
    j["pose"] = pose;
    try {
        const auto com = motion::center_of_mass(m);
        j["com"] = vec_json(com[frame]);
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::Input) throw;
        warn(e.message());
        j["com"] = nullptr;
    }
}

int run_info(const InfoArgs& args) {
    require_regular_file(args.path);  // a directory is not an unknown format
    const std::string ext = lower_extension(args.path);
    nlohmann::json j;
    if (ext == ".bvh") {
        const motion::BvhFile bvh = motion::read_bvh_file(args.path);
        const motion::Motion m = motion::bvh_to_motion(bvh, args.load);
        j["format"] = "bvh";
        j["frames"] = m.frame_count;
        j["fps"] = m.fps;
        j["frame_time_s"] = bvh.frame_time_s;
        j["duration_s"] = m.duration_s();
        nlohmann::json joints = nlohmann::json::array();
        for (const auto& joint : bvh.joints)
            if (!joint.end_site) joints.push_back(joint.name);
        j["joints"] = joints;
        j["channels"] = bvh.channel_count;
        j["points"] = m.point_names;
        j["roles"] = roles_json(m);
        j["units_in"] = m.units_in;
        j["up_axis_in"] = m.up_axis_in;
        j["stature_m"] = std::round(m.stature_m * 1e4) / 1e4;
        if (args.has_pose()) add_pose(j, m, args.pose);
    } else if (ext == ".c3d") {
        j = c3d_info(args.path, args.load);
        if (args.has_pose()) {
            const motion::Motion m = motion::load_motion(args.path, args.load);
            if (!j.contains("roles")) j["roles"] = roles_json(m);
            if (!j.contains("stature_m")) j["stature_m"] = std::round(m.stature_m * 1e4) / 1e4;
            add_pose(j, m, args.pose);
        }
    } else {
        throw_input_error(args.path, 0, "unknown motion format (expected .bvh or .c3d)");
    }
    std::cout << j.dump(2) << "\n";
    return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<InfoArgs>();
    auto* sub = app.add_subcommand("info", "Describe a motion file (BVH or C3D) as JSON on stdout");
    sub->add_option("MOTION", args->path, "Motion file (.bvh or .c3d)")->required();
    args->pose_option = sub->add_option(
        "--pose", args->pose,
        "Also print the world positions (metres, Z up) and CoM of this frame (0-based)");
    add_load_options(*sub, args->load);
    sub->callback([&exit_code, args] { exit_code = run_info(*args); });
}

}  // namespace iamatree::app
