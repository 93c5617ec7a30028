#pragma once
// One performer of a scene file ([[performer]] tables): a motion capture drawn as a stick
// figure (the paper's "Character" condition) — bones as capsules between joints, joints as
// spheres. Parsed and validated by parse_performer_spec; the motion is read and turned into
// FrameGeometry::performers by pipeline/ (performer_animation.h), so renderers never see it.
// Units: metres, degrees.
#include <string>

#include "core/math.h"
#include "core/toml_reader.h"
#include "scene/motion_options.h"

namespace iamatree::scene {

struct PerformerSpec {
    std::string name;
    std::string motion;  // BVH or C3D, absolute after loading
    // Load options as `analyze` takes them (units, up_axis, roles, markerset; absent = the
    // file's or the format's own); names checked by the pipeline at their scene lines.
    MotionOptionValues options;
    Vec3 position{0.0};    // where the root's ground projection at frame 0 goes
    double yaw_deg = 0.0;  // rotation about +Z, applied about that point
    double scale = 1.0;    // uniform, about that point
    double bone_radius = 0.02, joint_radius = 0.035;  // [m], after scaling
    std::string material = "performer";
    std::string file;     // the scene file, for messages
    int source_line = 0;  // line of the [[performer]] table, for messages
};

// Reads one [[performer]] table; unknown keys and out-of-range values are errors with
// file:line. `scene_dir` resolves the relative motion path.
PerformerSpec parse_performer_spec(const TomlTable& table, const std::string& scene_dir);

}  // namespace iamatree::scene
