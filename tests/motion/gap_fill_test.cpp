#include "motion/gap_fill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace iamatree::motion {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();

std::vector<Vec3> track(int frames, auto fn) {
    std::vector<Vec3> v;
    for (int f = 0; f < frames; ++f) v.push_back(fn(f));
    return v;
}

TEST(GapFill, LinearMotionIsFilledExactly) {
    auto v = track(20, [](int f) { return Vec3(f, 2.0 * f, -f); });
    for (int f = 6; f < 10; ++f) v[f] = Vec3(kNan);
    EXPECT_EQ(fill_gaps(v, 20, 1, 5), 4);
    for (int f = 0; f < 20; ++f) EXPECT_NEAR(glm::length(v[f] - Vec3(f, 2.0 * f, -f)), 0.0, 1e-12);
    EXPECT_TRUE(gap_stats(v, 20, 1).empty());
}

TEST(GapFill, SmoothMotionIsFilledClosely) {
    auto fn = [](int f) { return Vec3(std::sin(0.1 * f), std::cos(0.1 * f), 0.01 * f * f); };
    auto v = track(50, fn);
    for (int f = 20; f < 25; ++f) v[f] = Vec3(kNan);
    fill_gaps(v, 50, 1, 5);
    for (int f = 20; f < 25; ++f) EXPECT_NEAR(glm::length(v[f] - fn(f)), 0.0, 2e-3);
}

TEST(GapFill, LongAndEdgeGapsStayAndAreReported) {
    // Two points, frame-major. Point 0: a 6-frame gap (too long) and a leading gap.
    const int frames = 30;
    std::vector<Vec3> v(frames * 2, Vec3(1.0));
    for (int f = 0; f < 2; ++f) v[f * 2] = Vec3(kNan);
    for (int f = 10; f < 16; ++f) v[f * 2] = Vec3(kNan);
    v[20 * 2 + 1] = Vec3(kNan);  // point 1: a 1-frame gap, fillable
    EXPECT_EQ(fill_gaps(v, frames, 2, 5), 1);
    EXPECT_FALSE(std::isnan(v[20 * 2 + 1].x));
    const auto s = gap_stats(v, frames, 2);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].point, 0);
    EXPECT_EQ(s[0].count, 2);
    EXPECT_EQ(s[0].longest_frames, 6);
    EXPECT_EQ(s[0].missing_frames, 8);
}

TEST(GapFill, ZeroLimitFillsNothing) {
    std::vector<Vec3> v = {Vec3(0), Vec3(kNan), Vec3(2)};
    EXPECT_EQ(fill_gaps(v, 3, 1, 0), 0);
    EXPECT_TRUE(std::isnan(v[1].x));
}

}  // namespace
}  // namespace iamatree::motion
