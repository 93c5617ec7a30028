// `iamatree check PATTERN --frames RANGE [--scene SCENE] [-D key=value]... [--format text|json]`:
// which frames of a sequence are missing, torn (a file that does not decode whole or whose
// pixels do not match their pixelHash) or stale (made from other inputs than SCENE's), in the
// farm range syntax lsseq prints (`m:[3-4,9]`). Exit 0 only when every frame is present and
// current; 3 when some are not; 2 for bad input. docs/FARM.md "Checking a sequence".
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "app/cli_choice.h"
#include "app/commands.h"
#include "app/frame_status.h"
#include "app/render_common.h"
#include "core/log.h"
#include "scene/frame_range.h"
#include "scene/output_pattern.h"
#include "scene/scene.h"

namespace iamatree::app {

enum class CheckFormat { Text, Json };
inline constexpr EnumName<CheckFormat> kCheckFormatNames[] = {{CheckFormat::Text, "text"},
                                                              {CheckFormat::Json, "json"}};
constexpr std::span<const EnumName<CheckFormat>> enum_names(CheckFormat) {
    return kCheckFormatNames;
}

namespace {

struct CheckOptions {
    std::string pattern, frames, scene;
    std::vector<std::string> defines;
    CheckFormat format = CheckFormat::Text;
};

// The exit status of `check` when the set is incomplete (not an input error: the inputs are
// fine, the sequence is not done).
constexpr int kIncomplete = 3;

int run_check(const CheckOptions& o) {
    const std::vector<int> frames = scene::parse_frame_range(o.frames, "--frames");
    std::string expected;
    if (!o.scene.empty()) expected = versioned_hash(scene::load_scene(o.scene, o.defines).hash);
    RenderPlan layout;  // only its output naming
    layout.pattern = o.pattern;
    if (frames.size() > 1 && !scene::has_frame_token(layout.pattern))
        layout.pattern = scene::with_frame_token(layout.pattern);
    layout.display_only = check_output_extension(layout.pattern);

    std::map<FrameState, std::vector<int>> by_state;
    nlohmann::json problems = nlohmann::json::array();
    for (int f : frames) {
        const FrameStatus s = frame_status(layout.outputs(f), expected);
        by_state[s.state].push_back(f);
        if (s.state != FrameState::Current)
            problems.push_back({{"frame", f}, {"file", s.file}, {"problem", s.problem}});
    }
    auto range = [&](FrameState st) { return scene::format_frame_range(by_state[st]); };
    const bool complete = by_state[FrameState::Current].size() == frames.size();
    if (o.format == CheckFormat::Json) {
        nlohmann::json j = {{"pattern", layout.pattern},
                            {"frames", scene::format_frame_range(frames)},
                            {"scene", o.scene},
                            {"content_hash", expected},
                            {"complete", complete},
                            {"current", range(FrameState::Current)},
                            {"missing", range(FrameState::Missing)},
                            {"torn", range(FrameState::Torn)},
                            {"stale", range(FrameState::Stale)},
                            {"problems", problems}};
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("%s %s: %zu current", layout.pattern.c_str(),
                    scene::format_frame_range(frames).c_str(),
                    by_state[FrameState::Current].size());
        for (auto [st, tag] : {std::pair{FrameState::Missing, "m"},
                               std::pair{FrameState::Torn, "t"}, std::pair{FrameState::Stale, "s"}})
            if (!by_state[st].empty()) std::printf(" %s:[%s]", tag, range(st).c_str());
        std::printf("\n");
        for (const auto& p : problems)
            std::printf("  %d %s: %s\n", p["frame"].get<int>(),
                        p["file"].get<std::string>().c_str(),
                        p["problem"].get<std::string>().c_str());
    }
    std::fflush(stdout);
    return complete ? 0 : kIncomplete;
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check",
        "List missing, torn and stale frames of a rendered sequence (exit 0 only if complete)");
    sub->add_option("pattern", o->pattern, "Output pattern, as given to render -o (a.####.exr)")
        ->required();
    sub->add_option("-f,--frames", o->frames, "Frames to check (farm range syntax)")->required();
    sub->add_option("--scene", o->scene,
                    "Scene the frames must be current for (content hash); pass the same -D "
                    "overrides render had (--spp N is -D render.spp=N)");
    sub->add_option("-D,--define", o->defines, "Override a scene value, as for render");
    add_choice_option(*sub, "--format", o->format, "text (lsseq-style ranges) or json");
    sub->callback([o, &exit_code] { exit_code = run_check(*o); });
}

}  // namespace iamatree::app
