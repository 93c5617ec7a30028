// `iamatree synth`: the demo performer. Writes "The Disappearing Box" mime played in one of five
// emotions as a BVH file (motions/*.bvh are made with it; see motions/README.md).
#include <cstdint>
#include <cstdio>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "core/log.h"
#include "motion/synth/performer.h"

namespace iamatree::app {
namespace {

struct SynthArgs {
    std::string emotion;
    double seconds = 24.0;
    std::uint64_t seed = 1;
    double rate_hz = 200.0;
    std::string output;
};

int run_synth(const SynthArgs& args) {
    using namespace motion::synth;
    const auto emotion = emotion_from_name(args.emotion);
    if (!emotion)
        throw_input_error("", 0,
                          "unknown emotion '" + args.emotion +
                              "' (expected one of: " + emotion_names_list() + ")");
    SynthOptions options;
    options.emotion = *emotion;
    options.seconds = args.seconds;
    options.seed = args.seed;
    options.rate_hz = args.rate_hz;
    validate(options);
    const motion::BvhDocument doc = synthesize_performance(options);
    motion::write_bvh(args.output, doc);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", args.rate_hz);
    inform("wrote " + args.output + ": " + std::string(emotion_name(*emotion)) + ", " +
           std::to_string(doc.frame_count) + " frames at " + rate + " Hz, seed " +
           std::to_string(args.seed));
    return 0;
}

}  // namespace

void add_synth_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<SynthArgs>();
    auto* sub = app.add_subcommand(
        "synth",
        "Generate the demo performance (\"The Disappearing Box\" mime) in one emotion as BVH");
    sub->add_option("--emotion", args->emotion,
                    "cool, happy, neutral, sad or stressed (case-insensitive)")
        ->required();
    sub->add_option("--seconds", args->seconds, "Duration in seconds, 0 < S <= 600 (default 24)");
    sub->add_option("--seed", args->seed,
                    "Seed of the small timing/amplitude variations (default 1)");
    sub->add_option("--rate", args->rate_hz, "Frame rate in Hz, 10 to 1000 (default 200)");
    sub->add_option("-o,--output", args->output, "Output BVH file (written atomically)")
        ->required();
    sub->callback([&exit_code, args] { exit_code = run_synth(*args); });
}

}  // namespace iamatree::app
