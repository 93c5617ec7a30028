// [[calibration_set]] tables (scene/calibration_set.h).
#include "scene/calibration_set.h"

#include <algorithm>

namespace iamatree::scene {

CalibrationSetSpec parse_calibration_set(const TomlTable& t, const std::string& scene_dir) {
    CalibrationSetSpec s;
    s.file = t.file();
    s.source_line = t.line();
    s.name = t.required_string("name");
    if (s.name.empty()) t.fail("name", "must not be empty");
    const std::vector<std::string> motions = t.string_array("motions");
    if (motions.empty())
        t.fail("motions", "needs at least one motion file (motions = [\"a.bvh\", \"b.bvh\"])");
    for (const std::string& m : motions) {
        std::string p = existing_scene_file(t, "motions", m, scene_dir);
        if (std::find(s.motions.begin(), s.motions.end(), p) != s.motions.end())
            t.fail("motions", "lists " + p + " twice");
        s.motions.push_back(std::move(p));
    }
    s.mode = t.string("mode", s.mode);
    s.mode_line = t.line_of("mode");
    s.options = read_motion_option_values(t, scene_dir);
    t.reject_unknown();
    return s;
}

}  // namespace iamatree::scene
