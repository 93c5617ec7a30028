// sincos_turns against libm in double precision, over reduced and unreduced arguments.
#include "render/path/fast_trig.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/math.h"
#include "core/rng.h"

namespace iamatree::render {
namespace {

TEST(FastTrig, SincosTurnsMatchesLibmWithin3e7) {
    double worst = 0.0;
    auto check = [&](float turns) {
        float s, c;
        sincos_turns(turns, s, c);
        const double a = 2.0 * kPi * static_cast<double>(turns);
        worst = std::max({worst, std::fabs(s - std::sin(a)), std::fabs(c - std::cos(a))});
    };
    for (int i = 0; i <= 4096; ++i) check(static_cast<float>(i) / 4096.0f);  // octant edges exactly
    Rng rng = Rng::for_key(1, RngPurpose::Test, 0, 0, 0);
    for (int i = 0; i < 200000; ++i) check(rng.uniform_float());
    for (int i = 0; i < 20000; ++i) check(-3.0f + 6.0f * rng.uniform_float());  // rotated env maps
    EXPECT_LT(worst, 3e-7);
}

// The reduction by one truncation gives the bits of the two-floor reduction it replaced
// (q = floor(t + 1/2), quadrant = q - 4 floor(q / 4)), on sampling angles and far beyond.
TEST(FastTrig, ReductionIsTheFloorReductionBitForBit) {
    auto reference = [](float turns, float& s, float& c) {
        const float t = turns * 4.0f;
        const float q = std::floor(t + 0.5f);
        const float x = (t - q) * 1.57079632679489662f;
        const float x2 = x * x;
        const float sx =
            x *
            (1.0f + x2 * (-1.0f / 6.0f +
                          x2 * (1.0f / 120.0f + x2 * (-1.0f / 5040.0f + x2 * (1.0f / 362880.0f)))));
        const float cx =
            1.0f +
            x2 * (-0.5f + x2 * (1.0f / 24.0f + x2 * (-1.0f / 720.0f + x2 * (1.0f / 40320.0f))));
        const auto quadrant =
            static_cast<std::uint32_t>(static_cast<int>(q - 4.0f * std::floor(q * 0.25f)));
        const float values[4][2] = {{sx, cx}, {cx, -sx}, {-sx, -cx}, {-cx, sx}};
        s = values[quadrant][0];
        c = values[quadrant][1];
    };
    int checked = 0;
    auto check = [&](float turns) {
        float s, c, rs, rc;
        sincos_turns(turns, s, c);
        reference(turns, rs, rc);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(s), std::bit_cast<std::uint32_t>(rs)) << turns;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(c), std::bit_cast<std::uint32_t>(rc)) << turns;
        ++checked;
    };
    Rng rng = Rng::for_key(2, RngPurpose::Test, 0, 0, 0);
    for (int i = 0; i < 100000; ++i) check(-2.0f + 4.0f * rng.uniform_float());
    for (int i = -4096; i <= 4096; ++i) check(static_cast<float>(i) / 1024.0f);  // octant edges
    // Large arguments around the branch points 2^21 and 2^28 turns (t + 1/2 = 2^23, 2^30), and
    // every power of two up to 2^100.
    for (float base : {0x1p21f, 0x1p28f})
        for (float sign : {1.0f, -1.0f}) {
            float up = sign * base, down = up;
            for (int k = 0; k < 300; ++k) {  // 300 consecutive floats each way
                check(up);
                check(down);
                up = std::nextafter(up, sign * 0x1p100f);
                down = std::nextafter(down, 0.0f);
            }
        }
    for (int e = -30; e <= 100; ++e)
        for (float m : {1.0f, 1.25f, 1.5f, 1.75f, 1.125f}) {
            check(std::ldexp(m, e));
            check(-std::ldexp(m, e));
        }
    EXPECT_GT(checked, 100000);
}

TEST(FastTrig, QuadrantValuesAreExact) {
    float s, c;
    sincos_turns(0.0f, s, c);
    EXPECT_EQ(s, 0.0f);
    EXPECT_EQ(c, 1.0f);
    sincos_turns(0.25f, s, c);
    EXPECT_EQ(s, 1.0f);
    EXPECT_EQ(c, 0.0f);
    sincos_turns(0.5f, s, c);
    EXPECT_EQ(c, -1.0f);
    sincos_turns(-0.25f, s, c);
    EXPECT_EQ(s, -1.0f);
}

}  // namespace
}  // namespace iamatree::render
