#pragma once
// Options shared by `analyze` and `calibrate`: how motions are loaded and analysed — the rows of
// IAT_MOTION_OPTIONS (scene/motion_option_table.h), the same table the scene file's [[tree]]
// keys are read with — registered once on each subcommand.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "descriptors/descriptor_table.h"
#include "pipeline/motion_options.h"

namespace iamatree::app {

struct DescriptorCliOptions : pipeline::MotionOptions {
    std::vector<std::string> motions;
};

// The motion files and every row of the table (--rate too, which scenes do not set).
void add_descriptor_cli_options(CLI::App& sub, DescriptorCliOptions& o,
                                bool motions_required = true);
// The first of the table's flags given on `sub`'s command line, or "".
std::string given_motion_option(const CLI::App& sub);
// Only the Load rows (--units, --up-axis, --roles, --markerset); `info` uses it.
void add_load_options(CLI::App& sub, motion::LoadOptions& load);

// Output stem of a motion file ("dir/a.bvh" -> "a"); throws if two inputs share a stem.
std::vector<std::string> unique_stems(const std::vector<std::string>& paths);

}  // namespace iamatree::app
