#include "descriptors/windows.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace iamatree::descriptors {
namespace {

TEST(Windows, TrailingShrinksAtTheStart) {
    // T = 10 over valid frames [1, 98]: W(0) = {1}, W(5) = {1..5}, W(20) = {11..20}.
    EXPECT_EQ(window_range(0, 10, WindowAlign::Trailing, 1, 98).lo, 1);
    EXPECT_EQ(window_range(0, 10, WindowAlign::Trailing, 1, 98).hi, 1);
    EXPECT_EQ(window_range(5, 10, WindowAlign::Trailing, 1, 98).size(), 5);
    EXPECT_EQ(window_range(20, 10, WindowAlign::Trailing, 1, 98).lo, 11);
    EXPECT_EQ(window_range(20, 10, WindowAlign::Trailing, 1, 98).hi, 20);
    EXPECT_EQ(window_range(99, 10, WindowAlign::Trailing, 1, 98).hi, 98);
}

TEST(Windows, CentredIsFloorBeforeCeilAfter) {
    // T = 10: k-5 .. k+4; T = 1: k only.
    const FrameRange w = window_range(50, 10, WindowAlign::Centred, 0, 99);
    EXPECT_EQ(w.lo, 45);
    EXPECT_EQ(w.hi, 54);
    EXPECT_EQ(window_range(50, 1, WindowAlign::Centred, 0, 99).size(), 1);
    EXPECT_EQ(window_range(50, 1, WindowAlign::Trailing, 0, 99).size(), 1);
    EXPECT_EQ(window_range(98, 10, WindowAlign::Centred, 0, 99).hi, 99);
}

TEST(Windows, MeanOfARampShrinksAndNeverPadsWithZeros) {
    std::vector<double> x(30), out;
    for (int k = 0; k < 30; ++k) x[k] = k;
    WindowScratch s;
    windowed_mean(x, 4, WindowAlign::Trailing, 0, 29, s, out);
    EXPECT_DOUBLE_EQ(out[0], 0.0);
    EXPECT_DOUBLE_EQ(out[1], 0.5);
    EXPECT_DOUBLE_EQ(out[2], 1.0);
    EXPECT_DOUBLE_EQ(out[10], 8.5);  // (7+8+9+10)/4
    windowed_max(x, 4, WindowAlign::Trailing, 2, 27, out);
    EXPECT_DOUBLE_EQ(out[0], 2.0);
    EXPECT_DOUBLE_EQ(out[29], 27.0);
    EXPECT_DOUBLE_EQ(out[10], 10.0);
}

TEST(Windows, NanMakesOnlyTheWindowsContainingItNan) {
    std::vector<double> x(40, 1.0), out;
    x[20] = std::nan("");
    WindowScratch s;
    windowed_mean(x, 5, WindowAlign::Trailing, 0, 39, s, out);
    EXPECT_DOUBLE_EQ(out[19], 1.0);
    for (int k = 20; k <= 24; ++k) EXPECT_TRUE(std::isnan(out[k]));
    EXPECT_DOUBLE_EQ(out[25], 1.0);
    EXPECT_DOUBLE_EQ(out[39], 1.0);
    windowed_max(x, 5, WindowAlign::Trailing, 0, 39, out);
    EXPECT_TRUE(std::isnan(out[22]));
    EXPECT_DOUBLE_EQ(out[25], 1.0);
}

TEST(Windows, LongWindowsUsePrefixSumsWithTheSameResult) {
    std::vector<double> x(300), out;
    for (int k = 0; k < 300; ++k) x[k] = std::sin(0.1 * k) + 2.0;
    WindowScratch s;
    windowed_mean(x, 100, WindowAlign::Centred, 0, 299, s, out);
    double ref = 0.0;
    for (int q = 100; q <= 199; ++q) ref += x[q];
    EXPECT_NEAR(out[150], ref / 100.0, 1e-12);
}

TEST(Windows, AlignmentLabels) {
    EXPECT_EQ(enum_from_name<WindowAlign>("trailing"), WindowAlign::Trailing);
    EXPECT_EQ(enum_from_name<WindowAlign>("centred"), WindowAlign::Centred);
    EXPECT_EQ(enum_from_name<WindowAlign>("centered"), WindowAlign::Centred);  // alias
    EXPECT_EQ(enum_name(WindowAlign::Centred), "centred");                     // canonical
    EXPECT_EQ(enum_choices<WindowAlign>(true),
              (std::vector<std::string>{"trailing", "centred", "centered"}));
    EXPECT_FALSE(enum_from_name<WindowAlign>("middle"));
}

}  // namespace
}  // namespace iamatree::descriptors
