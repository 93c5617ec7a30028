#pragma once
// Where each tree's descriptor scaling comes from (docs/SCENES.md "Calibration"):
//   "scene"    — descriptors::calibrate over every tree's motion of the scene (the paper's rule:
//                the same factors for all); with fewer than two motions it scales a motion
//                against itself, so a warning names the problem and the fix;
//   "set:NAME" — over the motions of the [[calibration_set]] NAME, loaded and analysed with the
//                set's options (a set of one motion warns likewise);
//   a file     — a `iamatree calibrate` JSON, checked against the descriptor set and rate.
// The options each calibration was made with are compared with the tree's own
// (check_calibration_options): another analysis is an error, another load a warning.
#include <vector>

#include "descriptors/calibration.h"
#include "pipeline/motion_options.h"
#include "scene/calibration_set.h"
#include "scene/tree_spec.h"

namespace iamatree::pipeline {

// One calibration per tree; `options[i]` and `tables[i]` are tree i's.
std::vector<descriptors::Calibration> tree_calibrations(
    const std::vector<scene::TreeSpec>& trees, const std::vector<MotionOptions>& options,
    const std::vector<descriptors::DescriptorTable>& tables,
    const std::vector<scene::CalibrationSetSpec>& sets);

// The calibration of one [[calibration_set]]: its motions analysed with its options, the
// options recorded (what `iamatree calibrate` with the same flags writes).
descriptors::Calibration calibrate_set(const scene::CalibrationSetSpec& set);

}  // namespace iamatree::pipeline
