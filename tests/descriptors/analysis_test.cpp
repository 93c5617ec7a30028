// analyze_motion end to end on synthetic figures: columns, finiteness, rate consistency, gaps.
#include "descriptors/analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "descriptors/descriptor_csv.h"
#include "descriptors/summary.h"
#include "descriptors/synthetic_motion.h"
#include "support/test_support.h"

namespace iamatree::descriptors {
namespace {

TEST(Analysis, EveryColumnFiniteAtTheAnalysisRate) {
    const motion::Motion m = test::stick_figure(600, 200.0);
    const DescriptorTable t = analyze_motion(m);
    EXPECT_EQ(t.frame_count(), 600);
    EXPECT_DOUBLE_EQ(t.rate_hz, 200.0);
    EXPECT_DOUBLE_EQ(t.time_s[200], 1.0);
    ASSERT_EQ(t.columns.size(), descriptor_names().size());
    for (const auto& name : descriptor_names()) {
        const auto& c = t.column(name);
        ASSERT_EQ(c.size(), 600u) << name;
        for (double v : c) ASSERT_TRUE(std::isfinite(v)) << name;
    }
    // Plausible magnitudes for a standing figure: CoM near 1 m high, space effort ≥ 1.
    EXPECT_NEAR(stats_of(t.column("com_z")).mean, 1.0, 0.2);
    EXPECT_GE(stats_of(t.column("space_effort")).min, 1.0 - 1e-12);
    EXPECT_GT(stats_of(t.column("bounding_volume")).mean, 0.0);
}

TEST(Analysis, ComOffsetDoesNotDependOnHeading) {
    // The same figure turning (yaw rate 0.3 rad/s) or not: the body-frame offset agrees.
    const DescriptorTable a = analyze_motion(test::stick_figure(400, 200.0, 1.0, 0.0));
    const DescriptorTable b = analyze_motion(test::stick_figure(400, 200.0, 1.0, 0.3));
    for (const char* c : {"com_offset_x", "com_offset_y", "com_offset_z"})
        for (int k = 0; k < 400; k += 37)
            EXPECT_NEAR(a.column(c)[k], b.column(c)[k], 1e-9) << c << k;
}

TEST(Analysis, MoreEnergeticFigureHasHigherEfforts) {
    const DescriptorTable calm = analyze_motion(test::stick_figure(800, 200.0, 0.5));
    const DescriptorTable lively = analyze_motion(test::stick_figure(800, 200.0, 1.5));
    for (const char* c : {"time_effort", "time_effort_1", "weight_effort", "flow_effort"})
        EXPECT_GT(stats_of(lively.column(c)).mean, 2.0 * stats_of(calm.column(c)).mean) << c;
}

// Rate consistency: the same analytic motion sampled at 200 Hz, and at 30 Hz then resampled to
// 200 Hz by the natural spline. Stated tolerances on the mean over frames 0.5 s .. end − 0.5 s:
// positions-based (CoM, offsets, BV, Extensiveness, Space) 1 %, Weight (v²) 2 %, Time (a) 5 %,
// Shape 5 %, Flow (jerk of a piecewise cubic: its C² interpolant has piecewise-constant jerk) 25 %.
class RateConsistency : public ::testing::TestWithParam<double> {};

TEST_P(RateConsistency, At200HzVs30HzResampled) {
    const double duration = 6.0, energy = GetParam();
    const DescriptorTable hi =
        analyze_motion(test::stick_figure(static_cast<int>(duration * 200) + 1, 200.0, energy));
    const DescriptorTable lo =
        analyze_motion(test::stick_figure(static_cast<int>(duration * 30) + 1, 30.0, energy));
    ASSERT_EQ(lo.frame_count(), hi.frame_count());
    auto interior_mean = [](const DescriptorTable& t, const std::string& c) {
        double s = 0.0;
        int n = 0;
        for (int k = 100; k < t.frame_count() - 100; ++k, ++n) s += t.column(c)[k];
        return s / n;
    };
    const std::map<std::string, double> tol = {{"bounding_volume", 0.01},   {"extensiveness", 0.01},
                                               {"space_effort", 0.01},      {"weight_effort", 0.02},
                                               {"time_effort", 0.05},       {"time_effort_1", 0.05},
                                               {"shape_directional", 0.05}, {"flow_effort", 0.25}};
    for (const auto& [name, rel] : tol) {
        const double a = interior_mean(hi, name), b = interior_mean(lo, name);
        EXPECT_NEAR(b, a, rel * std::abs(a)) << name;
        std::printf("rate consistency (energy %.1f) %-18s 30 Hz/200 Hz = %.4f\n", energy,
                    name.c_str(), b / a);
    }
    for (const char* c :
         {"com_x", "com_y", "com_z", "com_offset_x", "com_offset_y", "com_offset_z"})
        EXPECT_NEAR(interior_mean(lo, c), interior_mean(hi, c), 2e-3) << c;  // metres
}

// energy 1: arms at 0.7 Hz; energy 3: 2.1 Hz with 3× the amplitude (fast waving).
INSTANTIATE_TEST_SUITE_P(Analysis, RateConsistency, ::testing::Values(1.0, 3.0));

TEST(Analysis, GapsFailByDefaultAndSkipGivesNanRows) {
    motion::Motion m = test::stick_figure(400, 200.0);
    const int hand = m.role(motion::Role::LeftHand);
    for (int k = 200; k < 205; ++k) m.at(k, hand) = Vec3(std::nan(""));
    try {
        analyze_motion(m);
        FAIL() << "a gap must be an error under gaps = fail";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("Hand_L"), std::string::npos) << e.what();
    }
    AnalysisOptions o;
    o.gaps = GapPolicy::Skip;
    const DescriptorTable t = analyze_motion(m, o);
    ASSERT_EQ(t.frame_count(), 400);
    for (int k = 200; k < 205; ++k)
        for (const auto& name : descriptor_names())
            EXPECT_TRUE(std::isnan(t.column(name)[k])) << name << k;
    // Far from the gap every value is finite and equals the gap-free analysis.
    const DescriptorTable clean = analyze_motion(test::stick_figure(400, 200.0));
    for (int k : {50, 150, 300, 399})
        for (const auto& name : descriptor_names()) {
            ASSERT_TRUE(std::isfinite(t.column(name)[k])) << name << k;
            EXPECT_NEAR(t.column(name)[k], clean.column(name)[k],
                        1e-9 * (1 + std::abs(clean.column(name)[k])))
                << name << k;
        }
}

TEST(Analysis, OptionNamesComeFromOneTable) {
    EXPECT_EQ(parse_enum<JointWeights>("mass", "joint weights"), JointWeights::Mass);
    EXPECT_EQ(parse_enum<GapPolicy>("skip", "gap policy"), GapPolicy::Skip);
    EXPECT_THROW(parse_enum<JointWeights>("heavy", "joint weights"), Error);
    EXPECT_THROW(parse_enum<GapPolicy>("ignore", "gap policy"), Error);
    EXPECT_EQ(enum_choices_text<JointWeights>(), "uniform, mass");
    EXPECT_EQ(enum_name(GapPolicy::Fail), "fail");
}

TEST(Analysis, OptionsAreChecked) {
    const motion::Motion m = test::stick_figure(100, 200.0);
    AnalysisOptions o;
    o.rate_hz = -1;
    EXPECT_THROW(analyze_motion(m, o), Error);
    EXPECT_THROW(analyze_motion(test::stick_figure(1, 200.0)), Error);
}

TEST(Analysis, MassWeightsCentredWindowsAndLowpassRun) {
    const motion::Motion m = test::stick_figure(400, 200.0);
    AnalysisOptions o;
    o.weights = JointWeights::Mass;
    o.window = WindowAlign::Centred;
    o.lowpass = true;
    o.lowpass_hz = 8.0;
    const DescriptorTable t = analyze_motion(m, o);
    for (const auto& name : descriptor_names())
        for (double v : t.column(name)) ASSERT_TRUE(std::isfinite(v)) << name;
    // Low-pass removes jerk: flow effort drops against the unfiltered analysis.
    EXPECT_LT(stats_of(t.column("flow_effort")).mean,
              stats_of(analyze_motion(m).column("flow_effort")).mean * 1.01);
}

TEST(DescriptorCsv, HeaderIsExactAndValuesRoundTrip) {
    EXPECT_EQ(
        csv_header(false),
        "frame,time_s,com_x,com_y,com_z,com_offset_x,com_offset_y,com_offset_z,bounding_volume,"
        "shape_directional,flow_effort,time_effort,time_effort_1,space_effort,weight_effort,"
        "extensiveness");
    const DescriptorTable t = analyze_motion(test::stick_figure(50, 200.0));
    const std::string path = (test::temp_dir() / "x.descriptors.csv").string();
    write_descriptor_csv(t, nullptr, path);
    const DescriptorTable back = read_descriptor_csv(path);
    ASSERT_EQ(back.frame_count(), 50);
    for (const auto& name : descriptor_names())
        for (int k = 0; k < 50; ++k) EXPECT_EQ(back.column(name)[k], t.column(name)[k]) << name;
    Calibration c;
    for (const auto& name : descriptor_names()) c.ranges[name] = Range{0.0, 1.0};
    write_descriptor_csv(t, &c, path);
    const std::string text = read_file(path);
    EXPECT_EQ(text.substr(0, text.find('\n')), csv_header(true));
    EXPECT_NE(csv_header(true).find(",n_bounding_volume,"), std::string::npos);
}

}  // namespace
}  // namespace iamatree::descriptors
