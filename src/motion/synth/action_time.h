#pragma once
// Moments of the demo performer's scenario by name: "incantations:start",
// "grabbing_the_box:end", "introduction_bow:middle". The time comes from the performer's own
// timeline (the phase boundaries `iamatree synth` drew for that emotion, duration and seed), so a
// figure that shows "the end of grabbing the box" stays right when the scenario changes.
//
//   start  = the phase's start + half the cross-fade (the first moment wholly in the phase;
//            0 for the first phase);
//   end    = the phase's end − half the cross-fade (the last moment wholly in it; the duration
//            for the last phase);
//   middle = halfway between start and end.
#include <span>
#include <string>

#include "core/enum_names.h"
#include "motion/synth/performer.h"
#include "motion/synth/scenario.h"

namespace iamatree::motion::synth {

// Phase names as typed in files (the scenario's names with '_' for spaces).
inline constexpr EnumName<Phase> kPhaseKeys[] = {{Phase::IntroBow, "introduction_bow"},
                                                 {Phase::Incantations, "incantations"},
                                                 {Phase::Grab, "grabbing_the_box"},
                                                 {Phase::Show, "showing_the_result"},
                                                 {Phase::FinalBow, "final_bow"}};
constexpr std::span<const EnumName<Phase>> enum_names(Phase) { return kPhaseKeys; }

enum class ActionPoint { Start, Middle, End };
inline constexpr EnumName<ActionPoint> kActionPointNames[] = {
    {ActionPoint::Start, "start"}, {ActionPoint::Middle, "middle"}, {ActionPoint::End, "end"}};
constexpr std::span<const EnumName<ActionPoint>> enum_names(ActionPoint) {
    return kActionPointNames;
}

struct ActionMoment {
    Phase phase = Phase::IntroBow;
    ActionPoint point = ActionPoint::Start;
};

// "PHASE:POINT" (e.g. "incantations:start"); throws an input error listing the accepted names.
ActionMoment parse_action_moment(const std::string& text);

// The timeline synthesize_poses plays for these options.
Timeline performer_timeline(const SynthOptions& options);

// Seconds from the start of the performance.
double action_time(const Timeline& timeline, ActionMoment moment);

}  // namespace iamatree::motion::synth
