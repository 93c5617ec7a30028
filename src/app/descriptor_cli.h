#pragma once
// Options shared by `analyze` and `calibrate`: how motions are loaded (passed to load_motion) and
// analysed (AnalysisOptions), registered once on each subcommand.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "descriptors/analysis.h"
#include "descriptors/descriptor_table.h"
#include "motion/load_motion.h"

namespace iamatree::app {

struct DescriptorCliOptions {
    std::vector<std::string> motions;
    motion::LoadOptions load;
    descriptors::AnalysisOptions analysis;
    double lowpass_hz = 0.0;  // 0 = off
};

void add_descriptor_cli_options(CLI::App& sub, DescriptorCliOptions& o);
// How motions are loaded (--units, --up-axis, --roles, --markerset); `info` uses it too.
void add_load_options(CLI::App& sub, motion::LoadOptions& load);

// Loads and analyses one motion with the options (lowpass_hz > 0 switches the filter on).
descriptors::DescriptorTable load_and_analyze(const std::string& path,
                                              const DescriptorCliOptions& o);

// Output stem of a motion file ("dir/a.bvh" -> "a"); throws if two inputs share a stem.
std::vector<std::string> unique_stems(const std::vector<std::string>& paths);

}  // namespace iamatree::app
