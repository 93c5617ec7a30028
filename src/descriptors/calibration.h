#pragma once
// Calibration: per-descriptor scaling ranges over a motion set (the paper scales all five motions
// by the same factors), stored as versioned JSON:
// {"format":"iamatree-calibration","version":1,"rate_hz":200,"mode":"robust",
//  "descriptors":{name:{"lo","hi","min","max","p1","p99"}},"motions":[...]}
#include <string>
#include <vector>

#include "descriptors/descriptor_table.h"

namespace iamatree::descriptors {

// mode "robust": lo/hi = p1/p99 over all finite frames of all tables; "minmax": lo/hi = min/max.
// All tables must share one rate. Throws an input error for an unknown mode or empty input.
Calibration calibrate(const std::vector<const DescriptorTable*>& tables,
                      CalibrationMode mode = CalibrationMode::Robust);

// Versioned JSON; errors name the file.
Calibration load_calibration(const std::string& path);
void save_calibration(const Calibration& c, const std::string& path);  // atomic

// Throws an input error naming `calibration_file` unless c's rate equals t's rate and c has a
// range for every descriptor of descriptor_names().
void check_compatible(const Calibration& c, const DescriptorTable& t,
                      const std::string& calibration_file);

}  // namespace iamatree::descriptors
