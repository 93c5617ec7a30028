#include "app/descriptor_cli.h"

#include <filesystem>
#include <map>

#include "core/error.h"

namespace iamatree::app {

void add_descriptor_cli_options(CLI::App& sub, DescriptorCliOptions& o) {
    sub.add_option("motions", o.motions, "Motion files (.bvh, .c3d)")
        ->required()
        ->check(CLI::ExistingFile);
    sub.add_option("--rate", o.analysis.rate_hz, "Analysis rate in Hz (default 200, the paper's)")
        ->check(CLI::Range(1.0, 10000.0));
    sub.add_option("--weights", o.analysis.weights,
                   "Joint weights: uniform (default) or mass (de Leva)")
        ->check(CLI::IsMember({"uniform", "mass"}));
    sub.add_option("--window", o.analysis.window, "Sliding windows: trailing (default) or centred")
        ->check(CLI::IsMember({"trailing", "centred", "centered"}));
    sub.add_option(
           "--lowpass", o.lowpass_hz,
           "Zero-phase 4th-order Butterworth on positions at this cutoff (Hz); off by default")
        ->check(CLI::PositiveNumber);
    sub.add_option("--gaps", o.analysis.gaps, "NaN gaps: fail (default) or skip (NaN rows)")
        ->check(CLI::IsMember({"fail", "skip"}));
    sub.add_option("--units", o.load.units, "Input units override: mm, cm, m, in")
        ->check(CLI::IsMember({"mm", "cm", "m", "in"}));
    sub.add_option("--up-axis", o.load.up_axis, "Input up axis override: x, y, z")
        ->check(CLI::IsMember({"x", "y", "z"}));
    sub.add_option("--markerset", o.load.markerset, "C3D marker set name or TOML file");
    sub.add_option("--roles", o.load.roles_file, "BVH joint->role override (TOML)");
}

descriptors::DescriptorTable load_and_analyze(const std::string& path,
                                              const DescriptorCliOptions& o) {
    descriptors::AnalysisOptions a = o.analysis;
    if (a.window == "centered") a.window = "centred";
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
