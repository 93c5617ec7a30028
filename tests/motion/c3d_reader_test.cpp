#include "motion/c3d_reader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "motion/c3d_motion.h"
#include "motion/c3d_test_writer.h"

namespace iamatree::motion {
namespace {

using test::C3dSpec;
using test::write_c3d;

struct Variant {
    C3dProcessor processor;
    bool float_storage;
};

class C3dVariants : public ::testing::TestWithParam<Variant> {};

TEST_P(C3dVariants, DecodesEveryProcessorAndStorage) {
    C3dSpec s;
    s.processor = GetParam().processor;
    s.float_storage = GetParam().float_storage;
    s.first_frame = 705;
    s.invalid = [](int f, int p) { return p == 1 && f >= 5 && f < 8; };
    const C3dFile f = parse_c3d(write_c3d(s), "synthetic.c3d");
    EXPECT_EQ(f.processor, s.processor);
    EXPECT_EQ(f.float_storage, s.float_storage);
    EXPECT_EQ(f.point_count, 3);
    EXPECT_EQ(f.frame_count, 20);
    EXPECT_EQ(f.first_frame, 705);
    EXPECT_DOUBLE_EQ(f.rate_hz, 100.0);
    EXPECT_NEAR(f.point_scale, 0.1, 1e-7);
    EXPECT_EQ(f.units, "mm");
    EXPECT_EQ(f.labels, (std::vector<std::string>{"A", "B", "C"}));
    EXPECT_EQ(f.x_screen, "+X");
    EXPECT_EQ(f.y_screen, "+Z");
    const double tol = s.float_storage ? 1e-3 : 0.05 + 1e-6;  // float vs half a quantum
    for (int fr = 0; fr < 20; ++fr)
        for (int p = 0; p < 3; ++p) {
            const float* q = &f.xyz[3 * (fr * 3 + p)];
            if (s.invalid(fr, p)) {
                EXPECT_TRUE(std::isnan(q[0]) && std::isnan(q[1]) && std::isnan(q[2]));
                EXPECT_LT(f.fourth[fr * 3 + p], 0.0f);
                continue;
            }
            const auto v = s.value(fr, p);
            EXPECT_NEAR(q[0], v[0], tol);
            EXPECT_NEAR(q[1], v[1], tol);
            EXPECT_NEAR(q[2], v[2], tol);
            EXPECT_EQ(f.fourth[fr * 3 + p], 2.0f);
        }
}

INSTANTIATE_TEST_SUITE_P(
    All, C3dVariants,
    ::testing::Values(Variant{C3dProcessor::Intel, false}, Variant{C3dProcessor::Intel, true},
                      Variant{C3dProcessor::Dec, false}, Variant{C3dProcessor::Dec, true},
                      Variant{C3dProcessor::Mips, false}, Variant{C3dProcessor::Mips, true}));

TEST(C3dReader, DecFloatConversion) {
    // DEC F-float 1.0 = 0x40800000 as words (0x4080, 0x0000), each little-endian.
    const unsigned char one[4] = {0x80, 0x40, 0x00, 0x00};
    const unsigned char minus_half[4] = {0x00, 0xC0, 0x00, 0x00};
    const unsigned char zero[4] = {0, 0, 0, 0};
    const C3dDecoder dec{C3dProcessor::Dec};
    EXPECT_EQ(dec.float32(one), 1.0f);
    EXPECT_EQ(dec.float32(minus_half), -0.5f);
    EXPECT_EQ(dec.float32(zero), 0.0f);
}

TEST(C3dReader, SkipsAnalogSamples) {
    for (bool fl : {false, true}) {
        C3dSpec s;
        s.float_storage = fl;
        s.analog_channels = 3;
        s.analog_spf = 4;
        const C3dFile f = parse_c3d(write_c3d(s), "a.c3d");
        EXPECT_EQ(f.analog_channels, 3);
        EXPECT_DOUBLE_EQ(f.analog_rate_hz, 400.0);
        EXPECT_EQ(f.analog_samples_per_frame, 4);
        EXPECT_EQ(f.analog_values_per_frame, 12);
        EXPECT_NEAR(f.xyz[3 * (19 * 3 + 2) + 2], s.value(19, 2)[2], 0.06);
    }
}

TEST(C3dReader, MoreLabelsStoredThanUsedAndLabels2) {
    C3dSpec s;
    s.labels = {"P1", "P2", "P3", "P4", "P5"};
    s.used = 2;
    C3dFile f = parse_c3d(write_c3d(s), "l.c3d");
    EXPECT_EQ(f.point_count, 2);
    EXPECT_EQ(f.labels, (std::vector<std::string>{"P1", "P2"}));

    C3dSpec t;
    t.labels = {"A", "B"};
    t.used = 4;
    t.extra.push_back({"POINT", "LABELS2", -1, {4, 2}, {}, "C   D   "});
    f = parse_c3d(write_c3d(t), "l2.c3d");
    EXPECT_EQ(f.labels, (std::vector<std::string>{"A", "B", "C", "D"}));
}

TEST(C3dReader, DuplicateAndEmptyLabelsAreMadeUniqueAndReported) {
    C3dSpec s;
    s.labels = {"X", "", "X", "X_2"};
    const C3dFile f = parse_c3d(write_c3d(s), "d.c3d");
    EXPECT_EQ(f.labels, (std::vector<std::string>{"X", "point2", "X_2", "X_2_2"}));
    EXPECT_EQ(f.label_notes.size(), 3u);
}

TEST(C3dReader, FrameCountOverflowConventions) {
    // Header last frame saturates at 65535; POINT:FRAMES (float) carries the real count.
    C3dSpec s;
    s.labels = {"A"};
    s.float_storage = true;
    s.frames = 70000;
    s.write_point_frames = true;
    s.value = [](int f, int) { return std::array<double, 3>{1.0 + f, 2.0, 3.0}; };
    C3dFile f = parse_c3d(write_c3d(s), "long.c3d");
    EXPECT_EQ(f.frame_count, 70000);
    EXPECT_FLOAT_EQ(f.xyz[3 * 69999], 70000.0f);

    // TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD as two int16 words (low, high).
    C3dSpec t = s;
    t.write_point_frames = false;
    t.first_frame = 10;
    const int end = 10 + 70000 - 1;
    t.extra.push_back({"TRIAL", "ACTUAL_START_FIELD", 2, {2}, {10, 0}, {}});
    t.extra.push_back({"TRIAL",
                       "ACTUAL_END_FIELD",
                       2,
                       {2},
                       {static_cast<double>(static_cast<std::int16_t>(end & 0xFFFF)),
                        static_cast<double>(end >> 16)},
                       {}});
    f = parse_c3d(write_c3d(t), "trial.c3d");
    EXPECT_EQ(f.frame_count, 70000);
    EXPECT_EQ(f.first_frame, 10);

    // No parameter: the count comes from the data size.
    C3dSpec u = s;
    u.write_point_frames = false;
    f = parse_c3d(write_c3d(u), "size.c3d");
    EXPECT_EQ(f.frame_count, 70000);  // the zero block padding is not read as frames
    EXPECT_GT(f.trailing_bytes, 0);
}

TEST(C3dReader, TrailingPaddingIsAccepted) {
    C3dSpec s;
    std::string b = write_c3d(s);
    b.append(3000, '\0');
    const C3dFile f = parse_c3d(b, "pad.c3d");
    EXPECT_EQ(f.frame_count, 20);
    EXPECT_GT(f.trailing_bytes, 3000);
}

// --- Malformed input: an input error naming the byte offset, quickly.
void expect_input_error(const std::string& bytes, const std::string& needle) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
        parse_c3d(bytes, "bad.c3d");
        ADD_FAILURE() << "no error for: " << needle;
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_GE(e.loc().byte_offset, 0) << e.what();
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("bad.c3d: byte "), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

TEST(C3dReader, MalformedInputIsReportedWithOffsetAndField) {
    const std::string good = write_c3d(C3dSpec{});
    expect_input_error(good.substr(0, 100), "header: truncated");
    std::string b = good;
    b[1] = 0x51;
    expect_input_error(b, "header key byte");
    b = good;
    b[0] = static_cast<char>(200);
    expect_input_error(b, "parameter-section pointer");
    b = good;
    b[0] = 0;
    expect_input_error(b, "parameter-section pointer");
    b = good;
    b[512 + 3] = 90;
    expect_input_error(b, "processor type");
    expect_input_error(good.substr(0, good.size() - 300), "data section truncated");

    C3dSpec s;
    s.rate = 0.0;
    expect_input_error(write_c3d(s), "rate");
    s = C3dSpec{};
    s.scale = std::nan("");
    expect_input_error(write_c3d(s), "SCALE");
    s = C3dSpec{};
    s.scale = 0.0;
    expect_input_error(write_c3d(s), "SCALE is 0");
    s = C3dSpec{};
    s.used = 30000;  // absurd: far more points than the data holds
    s.labels = {"A"};
    s.invalid = [](int, int) { return false; };
    s.frames = 1;
    {
        std::string x = write_c3d(s);
        expect_input_error(x.substr(0, 4096), "data section truncated");
    }
    // A parameter whose data runs past the end of the file.
    b = good.substr(0, 1024);
    for (std::size_t i = 516; i + 1 < b.size(); ++i)
        if (b.compare(i, 5, "SCALE") == 0) {
            b[i + 5 + 2 + 1] = 7;  // ndims
            for (int d = 0; d < 7; ++d) b[i + 5 + 2 + 2 + d] = static_cast<char>(255);
        }
    expect_input_error(b, "SCALE' data");
}

TEST(C3dReader, FuzzedBytesNeverCrash) {
    // Deterministic byte flips over a valid file: every outcome is a result or an input error.
    const std::string good = write_c3d(C3dSpec{});
    std::uint32_t state = 12345;
    for (int i = 0; i < 3000; ++i) {
        std::string b = good;
        for (int k = 0; k < 4; ++k) {
            state = state * 1664525u + 1013904223u;
            const std::size_t pos = (state >> 8) % 1100;
            state = state * 1664525u + 1013904223u;
            b[pos] = static_cast<char>(state >> 24);
        }
        try {
            (void)parse_c3d(b, "f.c3d");
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Input);
        }
    }
}

}  // namespace
}  // namespace iamatree::motion

namespace iamatree::motion {
namespace {

TEST(C3dReader, TenMegabytesParseInTensOfMilliseconds) {
    // 100 float points x 6250 frames = 10 MB of point data (docs/PERFORMANCE.md, ## C3D).
    C3dSpec s;
    s.float_storage = true;
    s.frames = 6250;
    s.labels.clear();
    for (int i = 0; i < 100; ++i) s.labels.push_back("M" + std::to_string(i));
    const std::string bytes = write_c3d(s);
    ASSERT_GT(bytes.size(), 10'000'000u);
    double best = 1e9;
    for (int rep = 0; rep < 5; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        const C3dFile f = parse_c3d(bytes, "big.c3d");
        best = std::min(
            best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        ASSERT_EQ(f.frame_count, 6250);
    }
    std::printf("parse_c3d: %.1f MB in %.1f ms (best of 5)\n", bytes.size() / 1e6, best * 1e3);
    const C3dFile f = parse_c3d(bytes, "big.c3d");
    LoadOptions o;
    o.markerset = "none";
    double best_motion = 1e9;
    for (int rep = 0; rep < 3; ++rep) {
        const auto t1 = std::chrono::steady_clock::now();
        const Motion m = c3d_to_motion(f, o);
        best_motion =
            std::min(best_motion,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
        ASSERT_EQ(m.point_count(), 100);
    }
    std::printf("c3d_to_motion: 6250 frames x 100 points in %.1f ms (best of 3)\n",
                best_motion * 1e3);
    EXPECT_LT(best, 0.5);  // generous for a loaded CI machine; typical figures are ~10x lower
}

}  // namespace
}  // namespace iamatree::motion
