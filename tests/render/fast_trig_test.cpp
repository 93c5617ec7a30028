// sincos_turns against libm in double precision, over reduced and unreduced arguments.
#include "render/path/fast_trig.h"

#include <gtest/gtest.h>

#include <cmath>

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
