#include "app/descriptor_cli.h"

#include <filesystem>
#include <map>

#include "app/cli_choice.h"
#include "core/error.h"

namespace iamatree::app {

void add_descriptor_cli_options(CLI::App& sub, DescriptorCliOptions& o) {
    sub.add_option("motions", o.motions, "Motion files (.bvh, .c3d)")
        ->required()
        ->check(CLI::ExistingFile);
    sub.add_option("--rate", o.analysis.rate_hz, "Analysis rate in Hz (default 200, the paper's)")
        ->check(CLI::Range(1.0, 10000.0));
    add_choice_option(sub, "--weights", o.analysis.weights,
                      "Joint weights: uniform or mass (de Leva segment masses)");
    add_choice_option(sub, "--window", o.analysis.window, "Sliding windows (trailing or centred)");
    sub.add_option(
           "--lowpass", o.lowpass_hz,
           "Zero-phase 4th-order Butterworth on positions at this cutoff (Hz); off by default")
        ->check(CLI::PositiveNumber);
    add_choice_option(sub, "--gaps", o.analysis.gaps, "NaN gaps: fail, or skip (NaN rows)");
    add_choice_option(sub, "--com", o.analysis.com,
                      "Centre of mass: body (de Leva, needs the body roles; default) or "
                      "markers-mean (a partial model, chosen explicitly)");
    sub.add_option("--max-duration", o.analysis.max_duration_s,
                   "Refuse motions longer than this many seconds, before analysing (default 3600)")
        ->check(CLI::PositiveNumber);
    add_load_options(sub, o.load);
}

void add_load_options(CLI::App& sub, motion::LoadOptions& load) {
    add_choice_option(sub, "--units", load.units,
                      "Length unit of the file (default: from the file for C3D, inferred from "
                      "the stature for BVH)");
    add_choice_option(sub, "--up-axis", load.up_axis,
                      "Up axis of the file (default: BVH y, C3D as stored)");
    sub.add_option("--roles", load.roles_file,
                   "BVH: TOML file overriding joint -> role (docs/MOTION.md)");
    sub.add_option("--markerset", load.markerset, "C3D marker set name or TOML file");
}

descriptors::DescriptorTable load_and_analyze(const std::string& path,
                                              const DescriptorCliOptions& o) {
    descriptors::AnalysisOptions a = o.analysis;
    a.lowpass = o.lowpass_hz > 0.0;
    if (a.lowpass) a.lowpass_hz = o.lowpass_hz;
    const motion::Motion m = motion::load_motion(path, o.load);
    try {
        return descriptors::analyze_motion(m, a);
    } catch (const Error& e) {
        if (e.kind() == ErrorKind::Input && e.loc().file.empty())
            throw_input_error(path, 0, e.message());
        throw;
    }
}

std::vector<std::string> unique_stems(const std::vector<std::string>& paths) {
    std::vector<std::string> stems;
    std::map<std::string, std::string> seen;
    for (const std::string& p : paths) {
        const std::string stem = std::filesystem::path(p).stem().string();
        auto [it, fresh] = seen.emplace(stem, p);
        if (!fresh)
            throw_input_error(p, 0,
                              "has the same file stem '" + stem + "' as " + it->second +
                                  "; outputs would overwrite each other");
        stems.push_back(stem);
    }
    return stems;
}

}  // namespace iamatree::app
