#include "motion/synth/performer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/rng.h"
#include "motion/synth/action_time.h"
#include "motion/synth/scenario.h"

namespace iamatree::motion::synth {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// Gesture parameters in degrees, blended linearly across phases before they become joint
// angles. Arm parameters per side: flex = forward raise, abd = sideways raise (outward),
// twist = internal rotation, elbow = flexion, wrist flex/dev.
enum G : int {
    Bow,
    SpineExt,
    SpineTwist,
    HeadPitch,
    HeadYaw,
    Knee,
    LFlex,
    LAbd,
    LTwist,
    LElbow,
    LWristFlex,
    LWristDev,
    LShrug,
    RFlex,
    RAbd,
    RTwist,
    RElbow,
    RWristFlex,
    RWristDev,
    RShrug,
    kGestureCount
};
using Gesture = std::array<double, kGestureCount>;

// Offset of the right-side parameter from the left one.
constexpr int kRight = RFlex - LFlex;

// A sudden short jerk (stressed): a C2 bump on one gesture parameter.
struct Twitch {
    double t0, duration, amplitude;
    int target;
};

// Seeded variations: small, so every seed plays the same scenario.
struct Variation {
    std::array<double, kPhaseCount> amplitude{};  // × (0.92 .. 1.08)
    std::array<double, kPhaseCount> frequency{};  // × (0.95 .. 1.05)
    std::array<double, 8> phase{};                // oscillation phases [rad]
    std::array<double, 3> tremor_hz{};
    double bow_depth = 1.0;
    std::vector<Twitch> twitches;
};

Variation make_variation(const EmotionStyle& style, double duration, std::uint64_t seed) {
    Rng rng = Rng::for_key(seed, RngPurpose::Synth, static_cast<std::uint64_t>(style.emotion), 1);
    Variation v;
    for (auto& a : v.amplitude) a = rng.uniform(0.92, 1.08);
    for (auto& f : v.frequency) f = rng.uniform(0.95, 1.05);
    for (auto& p : v.phase) p = rng.uniform(0.0, kTwoPi);
    constexpr std::array<double, 3> kTremorRatio{0.85, 1.0, 1.17};
    for (int i = 0; i < 3; ++i)
        v.tremor_hz[i] = style.tremor_hz * kTremorRatio[i] * rng.uniform(0.95, 1.05);
    v.bow_depth = rng.uniform(0.94, 1.06);
    const int count = static_cast<int>(std::lround(style.twitch_rate_hz * duration));
    constexpr std::array<int, 7> kTargets{HeadYaw, LShrug,     RShrug, LFlex,
                                          RFlex,   SpineTwist, LElbow};
    for (int i = 0; i < count; ++i) {
        Twitch tw;
        // Evenly spread with jitter, so twitches never pile up.
        tw.t0 = (i + rng.uniform(0.1, 0.7)) * duration / count;
        tw.duration = rng.uniform(0.12, 0.22);
        tw.amplitude =
            style.twitch_deg * rng.uniform(0.6, 1.2) * (rng.uniform_double() < 0.5 ? -1.0 : 1.0);
        tw.target = kTargets[static_cast<std::size_t>(rng.uniform_double() * kTargets.size()) %
                             kTargets.size()];
        if (tw.t0 + tw.duration < duration) v.twitches.push_back(tw);
    }
    return v;
}

class Performer {
public:
    Performer(const SynthOptions& o) : m_style(emotion_style(o.emotion)) {
        m_timeline = performer_timeline(o);
        m_var = make_variation(m_style, o.seconds, o.seed);
    }

    Pose pose_at(double t) const {
        Gesture g{};
        for (int p = 0; p < kPhaseCount; ++p) {
            const double w = m_timeline.weight(static_cast<Phase>(p), t);
            if (w <= 0.0) continue;
            const Gesture gp = phase_gesture(static_cast<Phase>(p), t);
            for (int i = 0; i < kGestureCount; ++i) g[i] += w * gp[i];
        }
        add_twitches(t, g);
        return to_pose(t, g);
    }

private:
    double track(double u, std::initializer_list<Key> keys) const {
        return key_track(u, std::span<const Key>(keys.begin(), keys.size()),
                         m_style.transition_fraction, m_style.onset_sharpness);
    }
    // Angular frequency of a gesture oscillation of base `hz` in phase p.
    double omega(Phase p, double hz) const {
        return kTwoPi * hz * m_style.tempo * m_var.frequency[static_cast<int>(p)];
    }
    double amp(Phase p) const { return m_style.amplitude * m_var.amplitude[static_cast<int>(p)]; }

    Gesture phase_gesture(Phase p, double t) const {
        const double u = m_timeline.progress(p, t);
        switch (p) {
            case Phase::IntroBow:
                return bow_gesture(p, u, t, false);
            case Phase::Incantations:
                return incantations(u, t);
            case Phase::Grab:
                return grab(u, t);
            case Phase::Show:
                return show(u, t);
            case Phase::FinalBow:
                return bow_gesture(p, u, t, true);
            case Phase::Count:
                break;
        }
        return {};
    }

    // Bow from the hips; one hand to the belly, the other arm sweeping out (mirrored in the final
    // bow).
    Gesture bow_gesture(Phase p, double u, double t, bool final_bow) const {
        Gesture g{};
        const double a = amp(p);
        const double depth = m_style.bow_depth_deg * m_var.bow_depth * (final_bow ? 1.15 : 1.0);
        const double b =
            track(u, {{0.0, 0.0}, {0.22, 0.0}, {0.5, 1.0}, {0.62, 1.0}, {0.9, 0.0}, {1.0, 0.0}});
        const double hand =
            track(u, {{0.0, 0.0}, {0.12, 0.0}, {0.38, 1.0}, {0.7, 1.0}, {0.94, 0.0}, {1.0, 0.0}});
        const double sweep =
            track(u, {{0.0, 0.0}, {0.1, 0.0}, {0.3, 1.0}, {0.55, 0.6}, {0.9, 0.0}, {1.0, 0.0}});
        g[Bow] = depth * b;
        g[HeadPitch] = 8.0 * b;
        // Hanging arms stay near vertical while the trunk pitches (0.8 of the bow's trunk angle).
        const double hang = 0.8 * g[Bow];
        const int belly = final_bow ? 0 : kRight;  // intro: right hand to belly; final: left
        const int out = final_bow ? kRight : 0;
        g[LFlex] = g[RFlex] = hang;
        g[LFlex + belly] += 30.0 * hand;
        g[LElbow + belly] += 85.0 * hand;
        g[LTwist + belly] += 55.0 * hand;
        g[LAbd + out] += (30.0 * a + m_style.openness_deg) * sweep;
        g[LFlex + out] += 15.0 * a * sweep;
        g[LElbow + out] += 15.0 * sweep;
        g[LWristDev + out] += 10.0 * a * sweep * std::sin(omega(p, 1.2) * t + m_var.phase[0]);
        return g;
    }

    // Hands circling over the imaginary box (alternating), a big raise of the arms mid-way,
    // eyes on the box then on the hands.
    Gesture incantations(double u, double t) const {
        Gesture g{};
        const Phase p = Phase::Incantations;
        const double a = amp(p);
        const double env = track(u, {{0.0, 0.0}, {0.12, 1.0}, {0.88, 1.0}, {1.0, 0.0}});
        const double high =
            track(u, {{0.0, 0.0}, {0.45, 0.0}, {0.58, 1.0}, {0.7, 1.0}, {0.84, 0.0}, {1.0, 0.0}});
        const double w = omega(p, 0.75);
        for (int side = 0; side < 2; ++side) {
            const int o = side * kRight;
            const double ph = w * t + m_var.phase[1] + side * kPi;
            g[LFlex + o] = env * (45.0 + 10.0 * a + 20.0 * a * std::sin(ph)) + high * 60.0 * a;
            g[LAbd + o] = env * (1.5 * m_style.openness_deg + 12.0 * a + 14.0 * a * std::cos(ph)) +
                          high * 20.0 * a;
            g[LElbow + o] = env * (50.0 + 20.0 * a * std::sin(ph + 0.8)) - high * 25.0;
            g[LTwist + o] = env * 15.0;
            g[LWristFlex + o] = env * 25.0 * a * std::sin(2.0 * ph + m_var.phase[2]);
            g[LWristDev + o] = env * 15.0 * a * std::cos(2.0 * ph);
        }
        g[SpineTwist] = env * 6.0 * a * std::sin(0.5 * w * t + m_var.phase[3]);
        g[SpineExt] = -high * 6.0;
        g[HeadPitch] = env * 12.0 - high * 28.0;
        g[HeadYaw] = env * 5.0 * a * std::sin(0.5 * w * t + m_var.phase[3]);
        return g;
    }

    // Lean and reach for the box, lift it to the chest (shaking it), press it until it vanishes.
    Gesture grab(double u, double t) const {
        Gesture g{};
        const Phase p = Phase::Grab;
        const double a = amp(p);
        const double reach =
            track(u, {{0.0, 0.0}, {0.22, 1.0}, {0.42, 1.0}, {0.6, 0.0}, {1.0, 0.0}});
        const double lift = track(u, {{0.0, 0.0}, {0.42, 0.0}, {0.6, 1.0}, {1.0, 1.0}});
        const double press = track(u, {{0.0, 0.0}, {0.7, 0.0}, {0.88, 1.0}, {1.0, 1.0}});
        const double shake =
            lift * (1.0 - press) * 8.0 * a * std::sin(omega(p, 1.5) * t + m_var.phase[4]);
        g[Bow] = reach * (12.0 + 6.0 * a);
        g[Knee] = reach * 8.0 * a;
        g[HeadPitch] = reach * 18.0 + lift * 6.0;
        for (int side = 0; side < 2; ++side) {
            const int o = side * kRight;
            g[LFlex + o] = reach * (48.0 + 6.0 * a) + lift * 68.0 + shake;
            g[LAbd + o] = reach * 4.0 + lift * 6.0 - press * 8.0;
            g[LElbow + o] = reach * 25.0 + lift * 85.0 + press * 10.0;
            g[LTwist + o] = reach * 10.0 + lift * 25.0 + press * 8.0;
            g[LWristFlex + o] = -lift * 15.0 + press * 10.0;
        }
        return g;
    }

    // "Ta-da": arms thrown open, chest and head up, hands waving gently; then lowered.
    Gesture show(double u, double t) const {
        Gesture g{};
        const Phase p = Phase::Show;
        const double a = amp(p);
        const double open = track(u, {{0.0, 0.0}, {0.22, 1.0}, {0.78, 1.0}, {1.0, 0.2}});
        const double w = omega(p, 0.9);
        for (int side = 0; side < 2; ++side) {
            const int o = side * kRight;
            const double ph = w * t + m_var.phase[5] + side * 0.6;
            g[LAbd + o] = open * (15.0 + 55.0 * a + 1.5 * m_style.openness_deg +
                                  8.0 * a * std::sin(0.5 * ph));
            g[LFlex + o] = open * 25.0;
            g[LElbow + o] = open * 10.0;
            g[LTwist + o] = -open * 30.0;
            g[LWristFlex + o] = -open * 20.0;
            g[LWristDev + o] = open * 15.0 * a * std::sin(2.0 * ph);
        }
        g[SpineExt] = -open * (5.0 + 5.0 * a);
        g[HeadPitch] = -open * 8.0 * a;
        g[HeadYaw] = open * 10.0 * a * std::sin(0.5 * w * t + m_var.phase[6]);
        return g;
    }

    void add_twitches(double t, Gesture& g) const {
        for (const auto& tw : m_var.twitches) {
            if (t < tw.t0 || t > tw.t0 + tw.duration) continue;
            g[tw.target] += tw.amplitude * smooth_bump((t - tw.t0) / tw.duration);
        }
    }

    // Sum of three incommensurate sines, amplitude ~1 (the stressed performer's tremor).
    double tremor(double t, double phase) const {
        double s = 0.0;
        for (int i = 0; i < 3; ++i)
            s += std::sin(kTwoPi * m_var.tremor_hz[i] * t + phase * (i + 1));
        return m_style.tremor_deg * s / 3.0 * 1.7;
    }

    // Gesture + emotional posture + breathing/sway/bounce/tremor -> joint angles (root at the
    // rest height; the ground contact is fixed afterwards).
    Pose to_pose(double t, const Gesture& g) const {
        const EmotionStyle& s = m_style;
        Pose pose;
        auto& A = pose.angles;
        auto at = [&A](Joint j) -> JointAngles& { return A[idx(j)]; };

        const double breath =
            s.breath_deg * std::sin(kTwoPi * 0.22 * (0.7 + 0.3 * s.tempo) * t + m_var.phase[7]);
        const double sway = s.sway_deg * std::sin(kTwoPi * s.sway_hz * t + m_var.phase[6]);
        const double bounce = s.bounce_deg * 0.5 * (1.0 - std::cos(kTwoPi * s.bounce_hz * t));
        const double knee = s.knee_flex_deg + g[Knee] + bounce;

        // Trunk: the bow pivots at the hips (legs counter-rotated), the rest bends the spine.
        at(Joint::Hips).x = 0.5 * g[Bow];
        at(Joint::Hips).z = sway;
        at(Joint::Spine).x = 0.25 * g[Bow] + 0.5 * (s.spine_flex_deg + g[SpineExt]) + 0.3 * breath;
        at(Joint::Spine).y = 0.5 * g[SpineTwist];
        at(Joint::Spine).z = -0.7 * sway;
        at(Joint::Spine1).x = 0.15 * g[Bow] + 0.5 * (s.spine_flex_deg + g[SpineExt]) - breath;
        at(Joint::Spine1).y = 0.5 * g[SpineTwist];
        at(Joint::Neck).x =
            0.05 * g[Bow] + s.neck_flex_deg + 0.4 * g[HeadPitch] + tremor(t, 0.3) * 0.3;
        at(Joint::Head).x =
            0.05 * g[Bow] + s.head_flex_deg + 0.6 * g[HeadPitch] + tremor(t, 1.1) * 0.5;
        at(Joint::Head).y = g[HeadYaw] + tremor(t, 2.3) * 0.5;
        at(Joint::Head).z = s.head_tilt_deg;

        for (int side = 0; side < 2; ++side) {
            const double m = side == 0 ? 1.0 : -1.0;  // mirror Z and Y for the right side
            const int o = side * kRight;
            const Joint clav = side == 0 ? Joint::LeftShoulder : Joint::RightShoulder;
            const Joint arm = side == 0 ? Joint::LeftArm : Joint::RightArm;
            const Joint fore = side == 0 ? Joint::LeftForeArm : Joint::RightForeArm;
            const Joint hand = side == 0 ? Joint::LeftHand : Joint::RightHand;
            const double flex = g[LFlex + o], abd = g[LAbd + o];
            // The clavicle follows an arm raised above ~60°.
            const double raise = std::max(flex, abd) - 60.0;
            const double follow = raise > 0.0 ? 0.2 * raise * raise / (raise + 20.0) : 0.0;
            const double tr = tremor(t, 0.7 + side * 1.9);
            at(clav).z = m * (s.shrug_deg + g[LShrug + o] + follow + 0.3 * breath);
            at(clav).y = -m * s.protraction_deg;
            // Arms never go through the thighs: at least 3° of abduction at rest.
            const double base_abd = std::max(3.0, 6.0 + 0.8 * s.openness_deg);
            // Slow small hand circles (sad): curved, hesitant paths (higher Shape Directional).
            const double circle = kTwoPi * 0.4 * s.tempo * t + side * 0.5 * kPi;
            at(arm).x = -flex + tr + s.hand_circle_deg * std::sin(circle);
            at(arm).z = m * (base_abd + abd + 0.6 * tr + s.hand_circle_deg * std::cos(circle));
            at(arm).y = -m * g[LTwist + o];
            at(fore).x = -(s.elbow_flex_deg + g[LElbow + o]) + 1.5 * tr;
            at(hand).x = -g[LWristFlex + o] + 2.0 * tr;
            at(hand).z = m * g[LWristDev + o];
        }

        // Legs: thigh forward by k, shank back by 2k, foot by k keeps the foot flat under the
        // hip; the thigh also cancels the pelvis pitch (bow) and roll (sway).
        for (int side = 0; side < 2; ++side) {
            const double m = side == 0 ? 1.0 : -1.0;
            const Joint up = side == 0 ? Joint::LeftUpLeg : Joint::RightUpLeg;
            const Joint leg = side == 0 ? Joint::LeftLeg : Joint::RightLeg;
            const Joint foot = side == 0 ? Joint::LeftFoot : Joint::RightFoot;
            at(up).x = -0.5 * g[Bow] - knee;
            at(up).z = m * s.stance_deg - sway;
            at(up).y = m * 6.0;
            at(leg).x = 2.0 * knee;
            at(foot).x = -knee;
            at(foot).z = -m * s.stance_deg;
        }
        return pose;
    }

    const EmotionStyle& m_style;
    Timeline m_timeline;
    Variation m_var;
};

// Soft minimum −k·ln Σ exp(−y_i / k) of the sole heights (smooth, unlike min), k = 0.3 cm.
double soft_min_height(const std::array<Vec3, 6>& contacts) {
    constexpr double k = 0.3;
    double lo = contacts[0].y;
    for (const auto& c : contacts) lo = std::min(lo, c.y);
    double sum = 0.0;
    for (const auto& c : contacts) sum += std::exp(-(c.y - lo) / k);
    return lo - k * std::log(sum);
}

Vec3 contact_centre(const std::array<Vec3, 6>& contacts) {
    Vec3 c{0.0};
    for (const auto& p : contacts) c += p;
    return c / static_cast<double>(contacts.size());
}

}  // namespace

void validate(const SynthOptions& o) {
    auto text = [](double x) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", x);
        return std::string(buf);
    };
    if (!(o.seconds > 0.0 && o.seconds <= 600.0))
        throw_input_error(
            "", 0,
            "--seconds " + text(o.seconds) + " is out of range (expected 0 < seconds <= 600)");
    if (!(o.rate_hz >= 10.0 && o.rate_hz <= 1000.0))
        throw_input_error(
            "", 0, "--rate " + text(o.rate_hz) + " is out of range (expected 10 to 1000 Hz)");
}

std::vector<Pose> synthesize_poses(const SynthOptions& o) {
    validate(o);
    const Performer performer(o);
    const int frames = std::max(1, static_cast<int>(std::lround(o.seconds * o.rate_hz)));

    // Ground contact: the feet's rest centre stays put (no sliding) and the soft-lowest sole
    // point sits on the floor; the lowest of the sole points at rest is the floor (y = 0).
    WorldPose world;
    Pose rest;
    forward_kinematics(rest, world);
    const Vec3 rest_centre = contact_centre(world.contacts);
    const double rest_floor = soft_min_height(world.contacts);

    std::vector<Pose> poses(static_cast<std::size_t>(frames));
    for (int k = 0; k < frames; ++k) {
        Pose pose = performer.pose_at(k / o.rate_hz);
        forward_kinematics(pose, world);
        const Vec3 c = contact_centre(world.contacts);
        pose.root_position.x -= c.x - rest_centre.x;
        pose.root_position.z -= c.z - rest_centre.z;
        pose.root_position.y -= soft_min_height(world.contacts) - rest_floor;
        poses[static_cast<std::size_t>(k)] = pose;
    }
    return poses;
}

BvhDocument to_bvh(const std::vector<Pose>& poses, double rate_hz) {
    BvhDocument doc;
    doc.joints = performer_joints();
    doc.frame_time_s = 1.0 / rate_hz;
    doc.frame_count = static_cast<int>(poses.size());
    const int channels = doc.channel_count();
    doc.values.reserve(poses.size() * static_cast<std::size_t>(channels));
    for (const Pose& p : poses) {
        doc.values.insert(doc.values.end(),
                          {p.root_position.x, p.root_position.y, p.root_position.z});
        for (const JointAngles& a : p.angles) doc.values.insert(doc.values.end(), {a.z, a.x, a.y});
    }
    return doc;
}

BvhDocument synthesize_performance(const SynthOptions& o) {
    return to_bvh(synthesize_poses(o), o.rate_hz);
}

}  // namespace iamatree::motion::synth
