// `iamatree calibrate MOTION... -o FILE.json [--mode robust|minmax]`: the scaling range of every
// descriptor over a motion set (the paper scales all five motions by the same factors).
#include <memory>

#include "app/cli_choice.h"
#include "app/commands.h"
#include "app/descriptor_cli.h"
#include "core/log.h"
#include "descriptors/calibration.h"
#include "pipeline/motion_options.h"

namespace iamatree::app {
namespace {

struct CalibrateOptions {
    DescriptorCliOptions common;
    std::string output;
    descriptors::CalibrationMode mode = descriptors::CalibrationMode::Robust;
};

int run_calibrate(const CalibrateOptions& o) {
    using namespace descriptors;
    std::vector<DescriptorTable> tables;
    for (const std::string& path : o.common.motions)
        tables.push_back(pipeline::load_and_analyze(path, o.common));
    std::vector<const DescriptorTable*> ptrs;
    for (const auto& t : tables) ptrs.push_back(&t);
    Calibration c = calibrate(ptrs, o.mode);
    c.motions = o.common.motions;
    c.options = pipeline::motion_options_record(o.common);  // checked by scenes and analyze
    save_calibration(c, o.output);
    inform("wrote " + o.output + " (" + std::string(enum_name(c.mode)) + ", " +
           std::to_string(tables.size()) + " motions)");
    return 0;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<CalibrateOptions>();
    auto* sub = app.add_subcommand("calibrate",
                                   "Scaling ranges of every descriptor over a motion set (JSON)");
    add_descriptor_cli_options(*sub, o->common);
    sub->add_option("-o,--output", o->output, "Calibration JSON to write")->required();
    add_choice_option(*sub, "--mode", o->mode,
                      "robust (p1/p99) or minmax (the paper's literal min/max)");
    sub->callback([&exit_code, o] { exit_code = run_calibrate(*o); });
}

}  // namespace iamatree::app
