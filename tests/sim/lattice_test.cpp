#include "sim/lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace iamatree::sim {
namespace {

// Analytic underdamped oscillator x'' = -(k x + c x')/m, x(0) = 1, x'(0) = 0.
double analytic(double m, double k, double c, double t) {
    const double w0 = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m));
    const double wd = w0 * std::sqrt(1 - zeta * zeta);
    return std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta * w0 / wd * std::sin(wd * t));
}

TEST(Lattice, Rk4ConvergesWithOrderFour) {
    const double m = 1e-3, k = 0.04, c = 0.002, T = 2.0;  // ~1 s period, zeta ~ 0.16
    double prev = 0.0;
    for (int n : {100, 200, 400, 800}) {
        const double err =
            std::abs(rk4_single_spring(m, k, c, 1.0, 0.0, T / n, n) - analytic(m, k, c, T));
        if (prev > 0.0) {
            const double order = std::log2(prev / err);
            EXPECT_NEAR(order, 4.0, 0.2) << "n=" << n;
        }
        prev = err;
    }
}

std::array<Vec3, 3> default_tips() {
    std::array<Vec3, 3> t;
    for (int i = 0; i < 3; ++i) {
        const double a = 2 * kPi * i / 3;
        t[static_cast<std::size_t>(i)] = glm::normalize(Vec3(std::cos(a), std::sin(a), 0.6)) * 0.6;
    }
    return t;
}

TEST(Lattice, NoInputIsExactlyAtRest) {
    Lattice l(default_tips());
    StageInputs in;
    in.centre = l.centre_at(1.0, Vec3(0.0));
    in.ks = stiffness_si(0.03);
    in.kd = damping_si(0.03);
    const auto x0 = l.tip_positions();
    for (int s = 0; s < 6000; ++s) l.step_rk4(1.0 / 200, in, in, in);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(l.tip_positions()[static_cast<std::size_t>(i)], x0[static_cast<std::size_t>(i)]);
        EXPECT_EQ(l.tip_velocities()[static_cast<std::size_t>(i)], Vec3(0.0));
    }
}

TEST(Lattice, NineSpringsWithRestLengthsFromTheInitialShape) {
    Lattice l(default_tips());
    for (int s = 0; s < kSpringCount; ++s) {
        EXPECT_GT(l.rest_length(s), 0.0);
        EXPECT_DOUBLE_EQ(l.spring_length(s, l.centre_rest()), l.rest_length(s)) << spring_name(s);
    }
    EXPECT_EQ(spring_name(0), "apex-tip0");
    EXPECT_EQ(spring_name(8), "centre-tip2");
}

// Free oscillation period of a tip displaced sideways, for spring factor f.
double period_s(double f) {
    Lattice l(default_tips());
    auto x = l.tip_positions();
    x[0] += Vec3(0.0, 0.02, 0.0);
    l.set_state(x, {});
    StageInputs in;
    in.centre = l.centre_at(1.0, Vec3(0.0));
    in.ks = stiffness_si(f);
    in.kd = 0.0;  // undamped, to read the natural period
    const double dt = 1.0 / 200;
    double prev = l.tip_positions()[0].y - default_tips()[0].y;
    std::vector<double> crossings;
    for (int s = 1; s < 20000 && crossings.size() < 3; ++s) {
        l.step_rk4(dt, in, in, in);
        const double y = l.tip_positions()[0].y - default_tips()[0].y;
        if (prev > 0 && y <= 0) crossings.push_back(s * dt);
        prev = y;
    }
    return crossings.size() >= 2 ? crossings[1] - crossings[0] : 1e9;
}

TEST(Lattice, BranchPeriodsAtThePerformersTempo) {
    // f = F/1000 over the Flow values of real captures (F ~ 3..200 m/s^3).
    EXPECT_LT(period_s(0.2), 1.0);
    EXPECT_GT(period_s(0.2), 0.2);
    EXPECT_GT(period_s(0.003), 1.0);
    EXPECT_LT(period_s(0.003), 4.0);
    const double mid = period_s(0.025);
    std::printf("branch period: %.3f s at f=0.2, %.3f s at f=0.025, %.3f s at f=0.003\n",
                period_s(0.2), mid, period_s(0.003));
    EXPECT_GT(mid, 0.5);
    EXPECT_LT(mid, 2.0);
}

TEST(Lattice, Rk4MarginAtTheStiffestAllowedSprings) {
    // omega * dt well below RK4's ~2.8 at the mapping's hard limit f = 0.5.
    const double omega = 2 * kPi / period_s(0.5);
    EXPECT_LT(omega / 200.0, 0.5);
}

}  // namespace
}  // namespace iamatree::sim
