#include "motion/synth/action_time.h"

#include "core/error.h"
#include "core/rng.h"

namespace iamatree::motion::synth {

ActionMoment parse_action_moment(const std::string& text) {
    const std::size_t colon = text.find(':');
    auto bad = [&](const std::string& why) -> ActionMoment {
        throw_input_error("", 0,
                          "action '" + text + "': " + why +
                              " (expected PHASE:POINT, PHASE one of " + enum_choices_text<Phase>() +
                              ", POINT one of " + enum_choices_text<ActionPoint>() +
                              ", e.g. incantations:start)");
    };
    if (colon == std::string::npos) return bad("no ':'");
    const auto phase = enum_from_name<Phase>(text.substr(0, colon));
    if (!phase) return bad("unknown phase '" + text.substr(0, colon) + "'");
    const auto point = enum_from_name<ActionPoint>(text.substr(colon + 1));
    if (!point) return bad("unknown point '" + text.substr(colon + 1) + "'");
    return {*phase, *point};
}

Timeline performer_timeline(const SynthOptions& o) {
    // The same key the performer draws its timeline with (performer.cpp), first draws.
    Rng rng = Rng::for_key(o.seed, RngPurpose::Synth, static_cast<std::uint64_t>(o.emotion), 0);
    return make_timeline(o.seconds, rng);
}

double action_time(const Timeline& tl, ActionMoment m) {
    const int p = static_cast<int>(m.phase);
    const double half = 0.5 * tl.blend_s;
    const double start = p == 0 ? 0.0 : tl.start(m.phase) + half;
    const double end = p == kPhaseCount - 1 ? tl.duration_s : tl.end(m.phase) - half;
    switch (m.point) {
        case ActionPoint::Start:
            return start;
        case ActionPoint::End:
            return end;
        case ActionPoint::Middle:
            break;
    }
    return 0.5 * (start + end);
}

}  // namespace iamatree::motion::synth
