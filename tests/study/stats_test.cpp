// Statistics of the study report against published tables and hand computations.
#include "study/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace iamatree::study {
namespace {

TEST(StudentT, QuantilesMatchPublishedTables) {
    // Two-sided 95 % critical values (any statistics textbook table, 6 significant digits).
    EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 1e-4);
    EXPECT_NEAR(student_t_quantile(0.975, 2), 4.30265, 1e-5);
    EXPECT_NEAR(student_t_quantile(0.975, 5), 2.57058, 1e-5);
    EXPECT_NEAR(student_t_quantile(0.975, 10), 2.22814, 1e-5);
    EXPECT_NEAR(student_t_quantile(0.975, 30), 2.04227, 1e-5);
    EXPECT_NEAR(student_t_quantile(0.95, 20), 1.72472, 1e-5);
    EXPECT_NEAR(student_t_quantile(0.995, 4), 4.60409, 1e-5);
    EXPECT_NEAR(student_t_quantile(0.025, 10), -2.22814, 1e-5);
    // Large df tends to the normal quantile.
    EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959964, 1e-5);
}

TEST(StudentT, CdfClosedForms) {
    // df = 1 is Cauchy: F(t) = 1/2 + atan(t)/pi; df = 2: F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
    for (double t : {-3.0, -0.5, 0.0, 0.7, 2.0, 10.0}) {
        EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / std::numbers::pi, 1e-12) << t;
        EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-12) << t;
    }
    EXPECT_NEAR(normal_cdf(1.959963985), 0.975, 1e-9);
}

TEST(MeanCI, HandComputed) {
    // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sample sd sqrt(32/7); half width t(0.975,7) sd/sqrt(8).
    const MeanCI m = mean_ci95({2, 4, 4, 4, 5, 5, 7, 9});
    EXPECT_EQ(m.n, 8);
    EXPECT_DOUBLE_EQ(m.mean, 5.0);
    EXPECT_NEAR(m.sd, std::sqrt(32.0 / 7.0), 1e-12);
    const double half = 2.364624252 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);
    EXPECT_NEAR(m.ci_low, 5.0 - half, 1e-8);
    EXPECT_NEAR(m.ci_high, 5.0 + half, 1e-8);
    const MeanCI one = mean_ci95({3});
    EXPECT_EQ(one.n, 1);
    EXPECT_EQ(one.ci_low, 3.0);
    EXPECT_EQ(one.ci_high, 3.0);
    EXPECT_EQ(mean_ci95({}).n, 0);
}

TEST(Wilcoxon, ExactDistributionMatchesTables) {
    // n = 5: 32 equally likely sign patterns; W+ = 0 only for all negative.
    EXPECT_DOUBLE_EQ(wilcoxon_exact_cdf(5, 0), 1.0 / 32);
    EXPECT_DOUBLE_EQ(wilcoxon_exact_cdf(5, 1), 2.0 / 32);
    EXPECT_DOUBLE_EQ(wilcoxon_exact_cdf(5, 3), 5.0 / 32);  // sums 0,1,2,3,{1,2}
    // Published critical values (two-sided alpha 0.05): n = 10 -> 8, n = 20 -> 52: P(W <= c)
    // <= 0.025 < P(W <= c + 1).
    EXPECT_LE(wilcoxon_exact_cdf(10, 8), 0.025);
    EXPECT_GT(wilcoxon_exact_cdf(10, 9), 0.025);
    EXPECT_NEAR(wilcoxon_exact_cdf(10, 8), 25.0 / 1024, 1e-15);
    EXPECT_LE(wilcoxon_exact_cdf(20, 52), 0.025);
    EXPECT_GT(wilcoxon_exact_cdf(20, 53), 0.025);
    // Symmetry of the null distribution.
    EXPECT_NEAR(wilcoxon_exact_cdf(12, 30) + wilcoxon_exact_cdf(12, 78 - 31), 1.0, 1e-15);
}

TEST(Wilcoxon, ExactWhenSmallAndUntied) {
    const WilcoxonResult r = wilcoxon_signed_rank({1.5, 2, 3, 4, 5});
    EXPECT_EQ(r.method, "exact");
    EXPECT_EQ(r.w_plus, 15);
    EXPECT_EQ(r.w_minus, 0);
    EXPECT_DOUBLE_EQ(r.p, 2.0 / 32);
    // Zeros are dropped: same test.
    const WilcoxonResult z = wilcoxon_signed_rank({0, 1.5, 2, 0, 3, 4, 5});
    EXPECT_EQ(z.n_zero, 2);
    EXPECT_EQ(z.n, 5);
    EXPECT_DOUBLE_EQ(z.p, r.p);
    // Ranks 1..6 with signs: - + + - + +: W+ = 2+3+5+6 = 16, W- = 5: p = 2 P(W <= 5).
    const WilcoxonResult m = wilcoxon_signed_rank({-0.1, 0.2, 0.3, -0.4, 0.5, 0.6});
    EXPECT_EQ(m.w_plus, 16);
    EXPECT_EQ(m.w_minus, 5);
    EXPECT_DOUBLE_EQ(m.p, 2 * wilcoxon_exact_cdf(6, 5));
    EXPECT_DOUBLE_EQ(m.p, 2 * 10.0 / 64);  // subsets of 1..6 with sum <= 5: 10
    EXPECT_EQ(wilcoxon_signed_rank({0, 0}).method, "none");
    EXPECT_EQ(wilcoxon_signed_rank({0, 0}).p, 1.0);
}

TEST(Wilcoxon, NormalApproximationWithTiesHandComputed) {
    // d = 1, 1, 1, -2, 3, 3: |d| ranks 2, 2, 2, 4, 5.5, 5.5; W+ = 17, W- = 4; n = 6.
    // mean 10.5; var = 6*7*13/24 - ((27-3) + (8-2))/48 = 22.75 - 0.625 = 22.125;
    // z = (17 - 10.5 - 0.5) / sqrt(22.125).
    const WilcoxonResult r = wilcoxon_signed_rank({1, 1, 1, -2, 3, 3});
    EXPECT_TRUE(r.ties);
    EXPECT_EQ(r.method, "normal");
    EXPECT_EQ(r.w_plus, 17);
    EXPECT_EQ(r.w_minus, 4);
    const double z = 6.0 / std::sqrt(22.125);
    EXPECT_NEAR(r.z, z, 1e-12);
    EXPECT_NEAR(r.p, std::erfc(z / std::sqrt(2.0)), 1e-12);
    EXPECT_NEAR(r.p, 0.2015, 1e-3);
}

TEST(Wilcoxon, LargeUntiedUsesNormal) {
    std::vector<double> d;
    for (int i = 1; i <= 60; ++i) d.push_back(i % 3 == 0 ? -i : i);
    const WilcoxonResult r = wilcoxon_signed_rank(d);
    EXPECT_EQ(r.method, "normal");
    EXPECT_FALSE(r.ties);
    EXPECT_EQ(r.w_plus + r.w_minus, 60 * 61 / 2);
}

}  // namespace
}  // namespace iamatree::study
