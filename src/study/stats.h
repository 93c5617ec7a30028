#pragma once
// The statistics of the study report, written from their definitions (docs/STUDY.md):
// Student t quantiles for 95 % confidence intervals, and the Wilcoxon signed-rank test.
#include <string>
#include <vector>

namespace iamatree::study {

// Regularised incomplete beta I_x(a, b) (continued fraction, Lentz; Numerical Recipes 6.4).
double incomplete_beta(double a, double b, double x);
// P(T <= t) for Student's t with df degrees of freedom (df > 0).
double student_t_cdf(double t, double df);
// The p-quantile of Student's t (0 < p < 1), by bisection on the CDF to ~1e-12.
double student_t_quantile(double p, double df);
// P(Z <= z), standard normal.
double normal_cdf(double z);

struct MeanCI {
    int n = 0;
    double mean = 0.0, sd = 0.0;         // sd: sample standard deviation (n - 1)
    double ci_low = 0.0, ci_high = 0.0;  // mean -/+ t(0.975, n-1) sd / sqrt(n); = mean when n < 2
};
MeanCI mean_ci95(const std::vector<double>& values);

struct WilcoxonResult {
    int n_pairs = 0;    // differences given
    int n_zero = 0;     // zero differences, dropped (Wilcoxon's original treatment)
    int n = 0;          // non-zero differences ranked
    bool ties = false;  // tied |differences| (mid-ranks used)
    double w_plus = 0.0, w_minus = 0.0;  // rank sums of positive / negative differences
    std::string method;  // "exact", "normal" or "none" (no non-zero difference: p = 1)
    double z = 0.0;      // normal method only (with tie and continuity corrections)
    double p = 1.0;      // two-sided
};
// Exact null distribution of W+ when n <= kWilcoxonExactMax and there are no ties; otherwise
// the normal approximation with the tie correction of the variance and a 0.5 continuity
// correction. Zeros are dropped in both.
constexpr int kWilcoxonExactMax = 50;
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences);

// P(W+ <= w) under H0 for n untied ranks 1..n (exact, counting subsets).
double wilcoxon_exact_cdf(int n, int w);

}  // namespace iamatree::study
