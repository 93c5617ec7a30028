// [[performer]] tables of a scene file (docs/SCENES.md "Performers").
#include "scene/performer_spec.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace iamatree::scene {

PerformerSpec parse_performer_spec(const TomlTable& t, const std::string& scene_dir) {
    PerformerSpec s;
    s.file = t.file();
    s.source_line = t.line();
    const std::string motion = t.required_string("motion");
    s.motion = existing_scene_file(t, "motion", motion, scene_dir);
    s.name = t.string("name", fs::path(motion).stem().string());
    if (s.name.empty()) t.fail("name", "must not be empty");
    s.options = read_motion_option_values(t, scene_dir, /*analysed=*/false);
    s.position = t.vec3("position", s.position);
    s.yaw_deg = t.number("yaw_deg", s.yaw_deg, -360.0, 360.0);
    s.scale = t.number("scale", s.scale, 1e-3, 1e3);
    s.bone_radius = t.number("bone_radius", s.bone_radius, 1e-4, 10.0);
    s.joint_radius = t.number("joint_radius", s.joint_radius, 0.0, 10.0);
    s.material = t.string("material", s.material);
    if (s.material.empty()) t.fail("material", "must not be empty");
    t.reject_unknown();
    return s;
}

}  // namespace iamatree::scene
