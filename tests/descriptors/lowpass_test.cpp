#include "descriptors/lowpass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace iamatree::descriptors {
namespace {

double amplitude_after_filter(double f_hz, double fc_hz) {
    const int n = 2000;
    const double fs = 200.0;
    std::vector<Vec3> x(n);
    for (int k = 0; k < n; ++k) x[k] = Vec3(std::sin(2 * kPi * f_hz * k / fs), 1.0, 0.0);
    lowpass_positions(x, n, 1, fs, fc_hz);
    double peak = 0.0;
    for (int k = 500; k < 1500; ++k) peak = std::max(peak, std::abs(x[k].x));
    EXPECT_NEAR(x[1000].y, 1.0, 1e-9);  // a constant passes unchanged
    return peak;
}

TEST(Lowpass, ButterworthZeroPhaseResponse) {
    // filtfilt squares the 4th-order Butterworth magnitude: |H|² = 1/(1 + (f/fc)^8).
    EXPECT_NEAR(amplitude_after_filter(1.0, 10.0), 1.0, 1e-3);
    EXPECT_NEAR(amplitude_after_filter(10.0, 10.0), 0.5, 0.02);
    EXPECT_LT(amplitude_after_filter(40.0, 10.0), 1e-3);
}

TEST(Lowpass, NoPhaseShift) {
    const int n = 1000;
    std::vector<Vec3> x(n);
    for (int k = 0; k < n; ++k) x[k] = Vec3(std::sin(2 * kPi * 2.0 * k / 200.0), 0, 0);
    auto y = x;
    lowpass_positions(y, n, 1, 200.0, 10.0);
    for (int k = 200; k < 800; ++k) EXPECT_NEAR(y[k].x, x[k].x, 2e-3);
}

TEST(Lowpass, RejectsCutoffAboveNyquist) {
    std::vector<Vec3> x(10, Vec3(0.0));
    EXPECT_THROW(lowpass_positions(x, 10, 1, 200.0, 150.0), Error);
    EXPECT_THROW(lowpass_positions(x, 10, 1, 200.0, 0.0), Error);
}

TEST(Lowpass, GapsSplitTheSignal) {
    std::vector<Vec3> x(100, Vec3(1.0));
    x[50] = Vec3(std::nan(""));
    lowpass_positions(x, 100, 1, 200.0, 10.0);
    EXPECT_TRUE(std::isnan(x[50].x));
    EXPECT_NEAR(x[49].x, 1.0, 1e-12);
    EXPECT_NEAR(x[51].x, 1.0, 1e-12);
}

}  // namespace
}  // namespace iamatree::descriptors
