#pragma once
// How a motion is loaded and analysed, as one value: the members the rows of IAT_MOTION_OPTIONS
// (scene/motion_option_table.h) set. The command line (app/descriptor_cli.h) and the scene file
// (scene/motion_options.h) fill the same struct from the same table; a calibration file records
// it (motion_options_record) and a tree's options are checked against that record.
#include <string>
#include <utility>
#include <vector>

#include "descriptors/analysis.h"
#include "descriptors/calibration.h"
#include "motion/load_motion.h"
#include "scene/motion_options.h"

namespace iamatree::pipeline {

struct MotionOptions {
    motion::LoadOptions load;
    descriptors::AnalysisOptions analysis;
    double lowpass_hz = 0.0;  // 0 = off (the `lowpass` key / --lowpass)
    // `analysis` with the low-pass folded in: what analyze_motion is given.
    descriptors::AnalysisOptions analysis_used() const;
};

// The options a scene table gives (absent keys keep the defaults, as absent flags do); an
// unknown name is an input error at the key's file:line naming the accepted ones.
MotionOptions motion_options(const scene::MotionOptionValues& values);

// load_motion + analyze_motion with the options; an input error without a file names `path`.
descriptors::DescriptorTable load_and_analyze(const std::string& path, const MotionOptions& o);

// The Load and Analysis rows as (key, value) in table order, the value in the scene file's
// spelling ("auto" for an unset load option, "off" for no low-pass, a file by its name).
std::vector<std::pair<std::string, std::string>> motion_options_record(const MotionOptions& o);

// Compares the options a calibration recorded with the ones a motion is analysed with: an
// Analysis row that differs is an input error at `where_file:where_line`, a Load row a warning
// (a calibration set may mix formats); both name the two values and the calibration. A
// calibration that records no options (older files) is not compared.
void check_calibration_options(const descriptors::Calibration& calibration,
                               const std::string& calibration_name, const MotionOptions& used,
                               const std::string& where_file, int where_line,
                               const std::string& what);

}  // namespace iamatree::pipeline
