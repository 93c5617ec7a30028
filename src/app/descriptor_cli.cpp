#include "app/descriptor_cli.h"

#include <filesystem>
#include <map>

#include "app/cli_choice.h"
#include "core/error.h"

namespace iamatree::app {

namespace {

using scene::MotionOptionGroup;
using scene::MotionOptionKind;

// One registration per member type of the table, the kind choosing the check.
template <class E>
void add_row(CLI::App& sub, const std::string& flag, E& target, MotionOptionKind,
             const std::string& help) {
    add_choice_option(sub, flag, target, help);
}
void add_row(CLI::App& sub, const std::string& flag, std::string& target, MotionOptionKind kind,
             const std::string& help) {
    CLI::Option* o = sub.add_option(flag, target, help);
    if (kind == MotionOptionKind::File) o->check(CLI::ExistingFile);
}
void add_row(CLI::App& sub, const std::string& flag, double& target, MotionOptionKind,
             const std::string& help) {
    sub.add_option(flag, target, help)->check(CLI::PositiveNumber);
}

// The table's rows on `sub`; only the Load rows unless `analysis`. `Options` has the members
// the rows name (MotionOptions, or a view of a LoadOptions alone).
template <class Options>
void add_rows(CLI::App& sub, Options& o, bool analysis) {
#define IAT_CLI_ROW(key, flag, group, member, kind, help)                \
    if (analysis || MotionOptionGroup::group == MotionOptionGroup::Load) \
        add_row(sub, flag, o.member, MotionOptionKind::kind, help);
    IAT_MOTION_OPTIONS(IAT_CLI_ROW)
#undef IAT_CLI_ROW
}

}  // namespace

void add_descriptor_cli_options(CLI::App& sub, DescriptorCliOptions& o, bool motions_required) {
    sub.add_option("motions", o.motions, "Motion files (.bvh, .c3d)")
        ->required(motions_required)
        ->check(CLI::ExistingFile);
    sub.add_option("--rate", o.analysis.rate_hz, "Analysis rate in Hz (default 200, the paper's)")
        ->check(CLI::Range(1.0, 10000.0));
    add_rows(sub, o, true);
}

std::string given_motion_option(const CLI::App& sub) {
    for (const scene::MotionOptionRow& row : scene::kMotionOptionRows)
        if (sub.count(std::string(row.flag)) > 0) return std::string(row.flag);
    return "";
}

void add_load_options(CLI::App& sub, motion::LoadOptions& load) {
    // Only the Load rows are registered; the other members exist for the table's sake.
    struct LoadView {
        motion::LoadOptions& load;
        descriptors::AnalysisOptions analysis;
        double lowpass_hz = 0.0;
    } view{load, {}, 0.0};
    add_rows(sub, view, false);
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
