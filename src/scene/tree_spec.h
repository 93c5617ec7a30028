#pragma once
// One tree of a scene file ([[tree]] tables), as pure data. Parsed and validated by
// parse_tree_spec; turned into descriptors, controls and a simulation by pipeline/.
// Paths are resolved relative to the scene file's directory. Units: metres, seconds.
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/toml_reader.h"
#include "scene/motion_options.h"

namespace iamatree::scene {

struct BranchSpec {
    Vec3 direction{1.0, 0.0, 0.6};  // from the trunk top towards the tip (normalised on load)
    double length = 0.6;            // trunk top -> tip distance [m]
    double radius_base = 0.035, radius_tip = 0.012;
};

struct LeafSpec {
    double rate_max = 200.0;     // particles/s per emitter at n(Time Effort T=1) = 1
    double birth_radius = 0.05;  // random birth position within this radius of the tip [m]
    double size = 0.06;          // quad edge at birth [m]; shrinks with age
    double lifetime_s = 0.0;     // 0 = until the leaf reaches the ground
};

// Where a tree's descriptor scaling comes from (`calibration = "scene"`, "set:NAME" or a file).
struct CalibrationSource {
    enum class Kind {
        Scene,  // over all the scene's trees' motions (the paper's rule)
        File,   // a `iamatree calibrate` JSON
        Set,    // a [[calibration_set]] of the scene (calibration_set.h)
    };
    Kind kind = Kind::Scene;
    std::string file;  // Kind::File: absolute path
    std::string set;   // Kind::Set: the set's name
    int line = 0;      // line of the `calibration` key, for messages
    bool is_scene() const { return kind == Kind::Scene; }
};

struct TreeSpec {
    std::string name;
    std::string motion;  // motion file (BVH/C3D), absolute after loading
    CalibrationSource calibration;
    MotionOptionValues options;  // how the motion is loaded and analysed (motion_options.h)
    std::string mapping;         // mapping TOML (Table 1 by default)
    std::string palette;         // leaf palette TOML (materials/leaves.toml by default)
    Vec3 position{0.0};          // trunk base on the ground
    double trunk_height = 1.0;
    double trunk_radius_base = 0.07, trunk_radius_top = 0.045;
    std::vector<BranchSpec> branches;  // exactly three
    LeafSpec leaves;
    std::uint64_t seed = 1;
    std::string bark_material = "bark";
    std::string leaf_material = "leaf";
    int source_line = 0;  // line of the [[tree]] table, for messages
};

// Reads one [[tree]] table; unknown keys and out-of-range values are errors with file:line.
// `scene_dir` resolves relative paths.
TreeSpec parse_tree_spec(const TomlTable& table, const std::string& scene_dir);

}  // namespace iamatree::scene
