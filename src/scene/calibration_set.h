#pragma once
// [[calibration_set]] tables of a scene file (docs/SCENES.md "Calibration sets"): a named set of
// captures a tree's descriptors are scaled against (`calibration = "set:NAME"`), so one tree —
// or trees of different captures — can be calibrated on a set that spans the emotions, as the
// paper calibrates its five motions together. The set's motions are loaded and analysed with
// the set's own options (the same keys as [[tree]]: scene/motion_option_table.h).
#include <string>
#include <vector>

#include "core/toml_reader.h"
#include "scene/motion_options.h"

namespace iamatree::scene {

struct CalibrationSetSpec {
    std::string name;
    std::vector<std::string> motions;  // absolute paths, in the file's order
    std::string mode = "robust";       // robust (p1/p99) or minmax; checked by pipeline/
    int mode_line = 0;
    MotionOptionValues options;
    std::string file;     // the scene file, for messages
    int source_line = 0;  // line of the [[calibration_set]] table
};

// Reads one [[calibration_set]]; unknown keys, an empty motion list, a missing file or a
// repeated motion are errors with file:line.
CalibrationSetSpec parse_calibration_set(const TomlTable& t, const std::string& scene_dir);

}  // namespace iamatree::scene
