// The demo performer: skeleton, determinism, ground contact, smoothness, and the emotion
// orderings the descriptors must later find (computed here from the performer's own FK with
// the formulas of docs/DESCRIPTORS.md spec §3.3, §3.5, §3.6 and the de Leva CoM of §5.1).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "motion/center_of_mass.h"
#include "motion/load_motion.h"
#include "motion/synth/performer.h"
#include "motion/synth/scenario.h"
#include "support/test_support.h"

namespace iamatree::motion::synth {
namespace {

constexpr double kRate = 200.0;

std::vector<WorldPose> world_poses(const std::vector<Pose>& poses) {
    std::vector<WorldPose> out(poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) forward_kinematics(poses[k], out[k]);
    return out;
}

Vec3 joint_m(const WorldPose& w, Joint j) { return w.joint[idx(j)] * 0.01; }

// Whole-body CoM, de Leva (1996) male fractions (docs/DESCRIPTORS.md spec §5.1); metres.
Vec3 centre_of_mass(const WorldPose& w) {
    auto seg = [&](Vec3 a, Vec3 b, double r) { return a + r * (b - a); };
    const Vec3 mid_hip = 0.5 * (joint_m(w, Joint::LeftUpLeg) + joint_m(w, Joint::RightUpLeg));
    Vec3 c = 0.0694 * seg(w.head_top * 0.01, joint_m(w, Joint::Neck), 0.5002) +
             0.4346 * seg(joint_m(w, Joint::Neck), mid_hip, 0.5138);
    const Joint arms[2][3] = {{Joint::LeftArm, Joint::LeftForeArm, Joint::LeftHand},
                              {Joint::RightArm, Joint::RightForeArm, Joint::RightHand}};
    const Joint legs[2][4] = {
        {Joint::LeftUpLeg, Joint::LeftLeg, Joint::LeftFoot, Joint::LeftToeBase},
        {Joint::RightUpLeg, Joint::RightLeg, Joint::RightFoot, Joint::RightToeBase}};
    const Vec3 tips[2] = {w.left_hand_tip * 0.01, w.right_hand_tip * 0.01};
    for (int s = 0; s < 2; ++s) {
        c += 0.0271 * seg(joint_m(w, arms[s][0]), joint_m(w, arms[s][1]), 0.5772);
        c += 0.0162 * seg(joint_m(w, arms[s][1]), joint_m(w, arms[s][2]), 0.4574);
        c += 0.0061 * seg(joint_m(w, arms[s][2]), tips[s], 0.40);
        c += 0.1416 * seg(joint_m(w, legs[s][0]), joint_m(w, legs[s][1]), 0.4095);
        c += 0.0433 * seg(joint_m(w, legs[s][1]), joint_m(w, legs[s][2]), 0.4395);
        c += 0.0137 * seg(joint_m(w, legs[s][2]), joint_m(w, legs[s][3]), 0.5);
    }
    return c;
}

struct Descriptors {
    double time_effort = 0.0;    // mean over frames of (1/N) Σ ‖a_i‖        [m/s²]
    double weight_effort = 0.0;  // mean over frames of max over 20 frames of (1/N) Σ ‖v_i‖²
    double extensiveness = 0.0;  // mean over frames of (1/7) Σ ‖x_e − CoM‖ [m]
    double shape_directional = 0.0;  // mean over 10-frame blocks of Σ_hands ½ Σ‖v×a‖ / Σ‖v‖³ [1/m]
};

Descriptors descriptors_of(Emotion e, std::uint64_t seed, double seconds = 24.0) {
    const auto world = world_poses(synthesize_poses({e, seconds, seed, kRate}));
    const int n = static_cast<int>(world.size());
    const double dt = 1.0 / kRate;
    Descriptors d;
    std::vector<double> energy(n, 0.0);
    for (int k = 1; k + 1 < n; ++k) {
        double acc = 0.0, en = 0.0;
        for (int j = 0; j < kJointCount; ++j) {
            const Vec3 xm = world[k - 1].joint[j] * 0.01, x0 = world[k].joint[j] * 0.01,
                       xp = world[k + 1].joint[j] * 0.01;
            acc += glm::length(xp - 2.0 * x0 + xm) / (dt * dt);
            const double v = glm::length(xp - xm) / (2.0 * dt);
            en += v * v;
        }
        d.time_effort += acc / kJointCount;
        energy[k] = en / kJointCount;
    }
    d.time_effort /= (n - 2);
    for (int k = 1; k + 1 < n; ++k) {
        double mx = 0.0;
        for (int i = std::max(1, k - 19); i <= k; ++i) mx = std::max(mx, energy[i]);
        d.weight_effort += mx;
    }
    d.weight_effort /= (n - 2);
    const Joint ext[] = {Joint::LeftHand, Joint::RightHand, Joint::LeftFoot, Joint::RightFoot,
                         Joint::LeftArm,  Joint::RightArm,  Joint::Head};
    for (const auto& w : world) {
        const Vec3 com = centre_of_mass(w);
        double s = 0.0;
        for (Joint j : ext) s += glm::length(joint_m(w, j) - com);
        d.extensiveness += s / 7.0;
    }
    d.extensiveness /= n;
    // Shape Directional (docs/DESCRIPTORS.md spec §3.1): blocks whose hand barely moves reuse the
    // previous value.
    std::array<double, 2> previous{0.0, 0.0};
    int blocks = 0;
    for (int b = 0; 10 * b + 10 < n - 1; ++b, ++blocks) {
        for (int s = 0; s < 2; ++s) {
            const int j = idx(s == 0 ? Joint::LeftHand : Joint::RightHand);
            double num = 0.0, den = 0.0;
            for (int k = std::max(1, 10 * b); k < 10 * b + 10; ++k) {
                const Vec3 v = (world[k + 1].joint[j] - world[k - 1].joint[j]) * 0.01 / (2.0 * dt);
                const Vec3 a =
                    (world[k + 1].joint[j] - 2.0 * world[k].joint[j] + world[k - 1].joint[j]) *
                    0.01 / (dt * dt);
                num += glm::length(glm::cross(v, a));
                den += std::pow(glm::length(v), 3.0);
            }
            if (den >= std::pow(0.05, 3.0) * 10) previous[s] = num / den;
            d.shape_directional += 0.5 * previous[s];
        }
    }
    d.shape_directional /= blocks;
    return d;
}

TEST(SynthEmotion, NamesAreCaseInsensitive) {
    EXPECT_EQ(emotion_from_name("HaPpY"), Emotion::Happy);
    EXPECT_EQ(emotion_from_name("stressed"), Emotion::Stressed);
    EXPECT_FALSE(emotion_from_name("angry").has_value());
    EXPECT_FALSE(emotion_from_name("").has_value());
    EXPECT_EQ(emotion_names_list(), "cool, happy, neutral, sad, stressed");
}

TEST(SynthSkeleton, RestPoseStandsOnTheFloorAt175cm) {
    WorldPose w;
    forward_kinematics(Pose{}, w);
    for (const auto& c : w.contacts) EXPECT_NEAR(c.y, 0.0, 1e-9);
    EXPECT_NEAR(w.head_top.y, kStatureCm, 1e-9);
    EXPECT_GT(w.joint[idx(Joint::LeftArm)].x, 0.0);  // performer's left is +X, facing +Z
    EXPECT_GT(w.left_toe_tip.z, w.joint[idx(Joint::LeftFoot)].z);
    EXPECT_EQ(performer_joints().size(), static_cast<std::size_t>(kJointCount));
    EXPECT_EQ(performer_joints()[0].channels.size(), 6u);
}

TEST(SynthSkeleton, RotationSignConventions) {
    // +x on the spine bends forward (head toward +Z); −x on an arm raises it forward.
    Pose bend;
    bend.angles[idx(Joint::Spine)].x = 30.0;
    WorldPose w;
    forward_kinematics(bend, w);
    EXPECT_GT(w.joint[idx(Joint::Head)].z, 10.0);
    Pose raise;
    raise.angles[idx(Joint::LeftArm)].x = -90.0;
    forward_kinematics(raise, w);
    EXPECT_NEAR(w.joint[idx(Joint::LeftHand)].y, w.joint[idx(Joint::LeftArm)].y, 1e-6);
    EXPECT_GT(w.joint[idx(Joint::LeftHand)].z, 50.0);
}

TEST(SynthScenario, EasingIsSmoothAndPhasesPartitionTime) {
    EXPECT_DOUBLE_EQ(smootherstep(0.0), 0.0);
    EXPECT_DOUBLE_EQ(smootherstep(1.0), 1.0);
    EXPECT_NEAR(ease(1.0, 1.0), 1.0, 1e-12);
    EXPECT_NEAR(smooth_bump(0.5), 1.0, 1e-12);
    Rng rng = Rng::for_key(1, RngPurpose::Test);
    const Timeline tl = make_timeline(24.0, rng);
    for (double t = 0.0; t <= 24.0; t += 0.01) {
        double sum = 0.0;
        for (int p = 0; p < kPhaseCount; ++p) sum += tl.weight(static_cast<Phase>(p), t);
        ASSERT_NEAR(sum, 1.0, 1e-12) << "t=" << t;
    }
    for (int p = 0; p < kPhaseCount; ++p) {
        const double len = tl.end(static_cast<Phase>(p)) - tl.start(static_cast<Phase>(p));
        EXPECT_GT(len, 0.12 * 24.0);
    }
}

TEST(SynthOptions, RejectsOutOfRangeValues) {
    EXPECT_THROW(validate({Emotion::Sad, 0.0, 1, 200.0}), Error);
    EXPECT_THROW(validate({Emotion::Sad, 600.5, 1, 200.0}), Error);
    EXPECT_THROW(validate({Emotion::Sad, std::nan(""), 1, 200.0}), Error);
    EXPECT_THROW(validate({Emotion::Sad, 10.0, 1, 9.0}), Error);
    EXPECT_THROW(validate({Emotion::Sad, 10.0, 1, 1001.0}), Error);
    EXPECT_NO_THROW(validate({Emotion::Sad, 600.0, 1, 1000.0}));
}

TEST(SynthPerformance, IsByteIdenticalForTheSameSeed) {
    const SynthOptions o{Emotion::Stressed, 6.0, 7, kRate};
    EXPECT_EQ(format_bvh(synthesize_performance(o)), format_bvh(synthesize_performance(o)));
}

TEST(SynthPerformance, SeedsVaryDetailsNotTheScenario) {
    const auto a = world_poses(synthesize_poses({Emotion::Happy, 24.0, 1, kRate}));
    const auto b = world_poses(synthesize_poses({Emotion::Happy, 24.0, 2, kRate}));
    ASSERT_EQ(a.size(), b.size());
    double max_diff = 0.0, mean_diff = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const double d = glm::length(a[k].joint[idx(Joint::Head)] - b[k].joint[idx(Joint::Head)]);
        max_diff = std::max(max_diff, d);
        mean_diff += d / a.size();
    }
    EXPECT_GT(max_diff, 0.5);    // different...
    EXPECT_LT(mean_diff, 12.0);  // ...but the same performance (head within ~10 cm on average) [cm]
}

TEST(SynthPerformance, FeetStayOnTheFloorAndMotionIsSmooth) {
    for (Emotion e :
         {Emotion::Cool, Emotion::Happy, Emotion::Neutral, Emotion::Sad, Emotion::Stressed}) {
        const auto world = world_poses(synthesize_poses({e, 24.0, 1, kRate}));
        ASSERT_EQ(world.size(), 4800u);
        double max_step = 0.0;
        for (std::size_t k = 0; k < world.size(); ++k) {
            double lowest = 1e9;
            for (const auto& c : world[k].contacts) lowest = std::min(lowest, c.y);
            ASSERT_GT(lowest, -1.0) << emotion_name(e) << " frame " << k;  // cm
            ASSERT_LT(lowest, 1.0) << emotion_name(e) << " frame " << k;
            EXPECT_GT(world[k].head_top.y, world[k].joint[idx(Joint::Hips)].y + 30.0);
            if (k == 0) continue;
            for (int j = 0; j < kJointCount; ++j)
                max_step =
                    std::max(max_step, glm::length(world[k].joint[j] - world[k - 1].joint[j]));
        }
        // No flips or jumps: no joint moves more than 3 cm in 5 ms (6 m/s).
        EXPECT_LT(max_step, 3.0) << emotion_name(e);
    }
}

TEST(SynthPerformance, EmotionOrderingsMatchRealCaptures) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        std::map<Emotion, Descriptors> d;
        for (Emotion e :
             {Emotion::Cool, Emotion::Happy, Emotion::Neutral, Emotion::Sad, Emotion::Stressed})
            d[e] = descriptors_of(e, seed);
        const auto& sad = d[Emotion::Sad];
        if (seed == 1)
            for (const auto& [e, x] : d)
                std::printf(
                    "  %-8s time_effort %.3f  weight_effort %.4f  extensiveness %.4f  shape_d "
                    "%.2f\n",
                    std::string(emotion_name(e)).c_str(), x.time_effort, x.weight_effort,
                    x.extensiveness, x.shape_directional);
        // Robust margins: at least ×1.5 on the efforts, +6 % on extensiveness.
        for (Emotion e : {Emotion::Happy, Emotion::Stressed}) {
            EXPECT_GT(d[e].time_effort, 1.5 * sad.time_effort)
                << emotion_name(e) << " seed " << seed;
            EXPECT_GT(d[e].weight_effort, 1.5 * sad.weight_effort)
                << emotion_name(e) << " seed " << seed;
        }
        EXPECT_GT(d[Emotion::Happy].extensiveness, 1.06 * sad.extensiveness) << "seed " << seed;
        // docs/DESCRIPTORS.md spec §6.4: slower, smaller sad paths are more curved than happy ones.
        EXPECT_GT(sad.shape_directional, d[Emotion::Happy].shape_directional) << "seed " << seed;
        // Arousal order of docs/DESCRIPTORS.md spec §6.7: cool and neutral between happy/stressed
        // and sad.
        for (Emotion e : {Emotion::Cool, Emotion::Neutral}) {
            EXPECT_GT(d[e].time_effort, sad.time_effort) << emotion_name(e);
            EXPECT_LT(d[e].time_effort,
                      std::min(d[Emotion::Happy].time_effort, d[Emotion::Stressed].time_effort));
        }
    }
}

// The BVH read back through the project's reader: rate, frames, stature, roles, and the same
// positions as the performer's FK (Y-up cm -> Z-up m: (x, y, z) -> (x, -z, y) / 100).
TEST(SynthReadBack, LoadMotionSeesThePerformerAsWritten) {
    const SynthOptions o{Emotion::Happy, 3.0, 1, kRate};
    const auto poses = synthesize_poses(o);
    const auto path = test::temp_dir() / "happy.bvh";
    write_bvh(path, to_bvh(poses, kRate));
    const Motion m = load_motion(path.string());
    EXPECT_DOUBLE_EQ(m.fps, 200.0);
    EXPECT_EQ(m.frame_count, 600);
    EXPECT_GT(m.stature_m, 1.65);  // the reader estimates stature from chain lengths
    EXPECT_LT(m.stature_m, 1.90);
    for (Role r : {Role::Pelvis, Role::Neck, Role::Head, Role::HeadTop, Role::LeftShoulder,
                   Role::RightShoulder, Role::LeftElbow, Role::RightElbow, Role::LeftHand,
                   Role::RightHand, Role::LeftHip, Role::RightHip, Role::LeftKnee, Role::RightKnee,
                   Role::LeftAnkle, Role::RightAnkle, Role::LeftToe, Role::RightToe})
        EXPECT_TRUE(m.has(r)) << role_name(r);
    EXPECT_EQ(m.point_names[m.role(Role::LeftShoulder)], "LeftArm");
    const auto& joints = performer_joints();
    WorldPose w;
    for (int k : {0, 299, 599}) {
        forward_kinematics(poses[k], w);
        for (int j = 0; j < kJointCount; ++j) {
            const int p = m.find_point(joints[j].name);
            ASSERT_GE(p, 0) << joints[j].name;
            const Vec3 expected = Vec3{w.joint[j].x, -w.joint[j].z, w.joint[j].y} * 0.01;
            EXPECT_LT(glm::length(m.at(k, p) - expected), 2e-4) << joints[j].name << " frame " << k;
        }
    }
}

// The same orderings computed on the Motion the reader returns, with the project's de Leva CoM.
TEST(SynthReadBack, OrderingsHoldOnTheLoadedFiles) {
    std::map<Emotion, Descriptors> d;
    const auto dir = test::temp_dir();
    for (Emotion e : {Emotion::Happy, Emotion::Sad, Emotion::Stressed}) {
        const auto path = dir / (std::string(emotion_name(e)) + ".bvh");
        write_bvh(path, synthesize_performance({e, 24.0, 1, kRate}));
        const Motion m = load_motion(path.string());
        std::vector<int> pts;
        for (const auto& j : performer_joints()) pts.push_back(m.find_point(j.name));
        const double dt = 1.0 / m.fps;
        const int n = m.frame_count;
        Descriptors x;
        std::vector<double> energy(n, 0.0);
        for (int k = 1; k + 1 < n; ++k) {
            double acc = 0.0, en = 0.0;
            for (int p : pts) {
                acc += glm::length(m.at(k + 1, p) - 2.0 * m.at(k, p) + m.at(k - 1, p)) / (dt * dt);
                const double v = glm::length(m.at(k + 1, p) - m.at(k - 1, p)) / (2.0 * dt);
                en += v * v;
            }
            x.time_effort += acc / pts.size() / (n - 2);
            energy[k] = en / pts.size();
        }
        for (int k = 1; k + 1 < n; ++k) {
            double mx = 0.0;
            for (int i = std::max(1, k - 19); i <= k; ++i) mx = std::max(mx, energy[i]);
            x.weight_effort += mx / (n - 2);
        }
        const auto com = center_of_mass(m);
        for (int k = 0; k < n; ++k) {
            double s = 0.0;
            for (Role r : {Role::LeftHand, Role::RightHand, Role::LeftAnkle, Role::RightAnkle,
                           Role::LeftShoulder, Role::RightShoulder, Role::Head})
                s += glm::length(m.at(k, m.role(r)) - com[k]);
            x.extensiveness += s / 7.0 / n;
        }
        d[e] = x;
    }
    for (Emotion e : {Emotion::Happy, Emotion::Stressed}) {
        EXPECT_GT(d[e].time_effort, 1.5 * d[Emotion::Sad].time_effort) << emotion_name(e);
        EXPECT_GT(d[e].weight_effort, 1.5 * d[Emotion::Sad].weight_effort) << emotion_name(e);
    }
    EXPECT_GT(d[Emotion::Happy].extensiveness, 1.06 * d[Emotion::Sad].extensiveness);
}

TEST(SynthCli, WritesADeterministicFile) {
    const auto dir = test::temp_dir();
    const auto a = (dir / "a.bvh").string(), b = (dir / "b.bvh").string(),
               c = (dir / "c.bvh").string();
    auto r = test::run_cli({"synth", "--emotion", "HAPPY", "--seconds", "2", "-o", a});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = test::run_cli({"synth", "--emotion", "happy", "--seconds", "2", "--seed", "1", "-o", b});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = test::run_cli({"synth", "--emotion", "happy", "--seconds", "2", "--seed", "5", "-o", c});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string ta = read_file(a);
    EXPECT_EQ(ta.rfind("HIERARCHY\nROOT Hips\n", 0), 0u);
    EXPECT_NE(ta.find("Frames: 400\nFrame Time: 0.005\n"), std::string::npos);
    EXPECT_EQ(ta, read_file(b));
    EXPECT_NE(ta, read_file(c));
}

TEST(SynthCli, BadArgumentsExitTwoWithTheAcceptedValues) {
    const auto out = (test::temp_dir() / "x.bvh").string();
    auto r = test::run_cli({"synth", "--emotion", "angry", "-o", out});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("iamatree: error:"), std::string::npos);
    EXPECT_NE(r.err.find("cool, happy, neutral, sad, stressed"), std::string::npos) << r.err;
    for (const char* s : {"0", "-1", "601"}) {
        r = test::run_cli({"synth", "--emotion", "sad", "--seconds", s, "-o", out});
        EXPECT_EQ(r.exit_code, 2) << s;
        EXPECT_NE(r.err.find("0 < seconds <= 600"), std::string::npos) << r.err;
    }
    for (const char* hz : {"9", "1001"}) {
        r = test::run_cli({"synth", "--emotion", "sad", "--rate", hz, "-o", out});
        EXPECT_EQ(r.exit_code, 2) << hz;
        EXPECT_NE(r.err.find("10 to 1000"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace iamatree::motion::synth
