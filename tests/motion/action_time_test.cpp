// Named moments of the demo performer's scenario (motion/synth/action_time.h).
#include "motion/synth/action_time.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace iamatree::motion::synth {
namespace {

TEST(ActionTime, ParsesPhaseAndPoint) {
    const ActionMoment m = parse_action_moment("grabbing_the_box:end");
    EXPECT_EQ(m.phase, Phase::Grab);
    EXPECT_EQ(m.point, ActionPoint::End);
    EXPECT_EQ(parse_action_moment("incantations:start").phase, Phase::Incantations);
    EXPECT_EQ(parse_action_moment("final_bow:middle").point, ActionPoint::Middle);
    for (const char* bad : {"incantations", "dance:start", "incantations:later", ":start", ""}) {
        try {
            parse_action_moment(bad);
            FAIL() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Input);
            EXPECT_NE(std::string(e.what()).find("introduction_bow"), std::string::npos)
                << e.what();
        }
    }
}

TEST(ActionTime, MomentsLieWhollyInTheirPhase) {
    for (Emotion e : {Emotion::Happy, Emotion::Sad, Emotion::Stressed}) {
        SynthOptions o;
        o.emotion = e;
        o.seconds = 24.0;
        const Timeline tl = performer_timeline(o);
        for (const auto& p : kPhaseKeys) {
            const double s = action_time(tl, {p.value, ActionPoint::Start});
            const double m = action_time(tl, {p.value, ActionPoint::Middle});
            const double t = action_time(tl, {p.value, ActionPoint::End});
            EXPECT_LT(s, m);
            EXPECT_LT(m, t);
            EXPECT_GE(s, tl.start(p.value));
            EXPECT_LE(t, tl.end(p.value));
            // Past the cross-fades: the performer plays only this phase there.
            EXPECT_NEAR(tl.weight(p.value, s), 1.0, 1e-12) << p.name;
            EXPECT_NEAR(tl.weight(p.value, t), 1.0, 1e-12) << p.name;
        }
        EXPECT_DOUBLE_EQ(action_time(tl, {Phase::IntroBow, ActionPoint::Start}), 0.0);
        EXPECT_DOUBLE_EQ(action_time(tl, {Phase::FinalBow, ActionPoint::End}), 24.0);
    }
}

TEST(ActionTime, EachPerformerHasItsOwnTimeline) {
    // The seed jitters the phase shares per emotion: the same moment falls at different times,
    // which is why figures read it from each performer rather than typing one time.
    SynthOptions happy, sad;
    happy.emotion = Emotion::Happy;
    sad.emotion = Emotion::Sad;
    const ActionMoment m{Phase::Grab, ActionPoint::End};
    const double th = action_time(performer_timeline(happy), m);
    const double ts = action_time(performer_timeline(sad), m);
    EXPECT_NE(th, ts);
    EXPECT_NEAR(th, ts, 0.1 * 24.0);
    // Deterministic and scaled with the duration.
    EXPECT_DOUBLE_EQ(th, action_time(performer_timeline(happy), m));
    happy.seconds = 48.0;
    EXPECT_NEAR(action_time(performer_timeline(happy), {Phase::Grab, ActionPoint::Middle}),
                2.0 * action_time(performer_timeline(SynthOptions{Emotion::Happy, 24.0, 1, 200.0}),
                                  {Phase::Grab, ActionPoint::Middle}),
                1e-9);
}

}  // namespace
}  // namespace iamatree::motion::synth
