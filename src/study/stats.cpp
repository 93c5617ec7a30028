#include "study/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace iamatree::study {

namespace {

// Continued fraction of I_x(a, b), modified Lentz (NR 6.4 betacf).
double beta_continued_fraction(double a, double b, double x) {
    const double tiny = 1e-300, eps = 1e-15;
    double qab = a + b, qap = a + 1.0, qam = a - 1.0;
    double c = 1.0, d = 1.0 - qab * x / qap;
    if (std::fabs(d) < tiny) d = tiny;
    d = 1.0 / d;
    double h = d;
    for (int m = 1; m <= 10000; ++m) {
        const double m2 = 2.0 * m;
        double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 + aa * d;
        if (std::fabs(d) < tiny) d = tiny;
        c = 1.0 + aa / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        h *= d * c;
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 + aa * d;
        if (std::fabs(d) < tiny) d = tiny;
        c = 1.0 + aa / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (std::fabs(del - 1.0) < eps) break;
    }
    return h;
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                  a * std::log(x) + b * std::log1p(-x));
    // The fraction converges fast for x < (a+1)/(a+b+2); use the symmetry otherwise.
    if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
    return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double df) {
    IAT_CHECK(df > 0.0);
    const double tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t));
    return t >= 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
    IAT_CHECK(p > 0.0 && p < 1.0 && df > 0.0);
    if (p == 0.5) return 0.0;
    if (p < 0.5) return -student_t_quantile(1.0 - p, df);
    double lo = 0.0, hi = 1.0;
    while (student_t_cdf(hi, df) < p) hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        (student_t_cdf(mid, df) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

MeanCI mean_ci95(const std::vector<double>& values) {
    MeanCI r;
    r.n = static_cast<int>(values.size());
    if (r.n == 0) return r;
    double sum = 0.0;
    for (double v : values) sum += v;
    r.mean = sum / r.n;
    r.ci_low = r.ci_high = r.mean;
    if (r.n < 2) return r;
    double ss = 0.0;
    for (double v : values) ss += (v - r.mean) * (v - r.mean);
    r.sd = std::sqrt(ss / (r.n - 1));
    const double half = student_t_quantile(0.975, r.n - 1) * r.sd / std::sqrt(double(r.n));
    r.ci_low = r.mean - half;
    r.ci_high = r.mean + half;
    return r;
}

double wilcoxon_exact_cdf(int n, int w) {
    IAT_CHECK(n >= 0 && n <= 60);
    if (w < 0) return 0.0;
    const int max_sum = n * (n + 1) / 2;
    if (w >= max_sum) return 1.0;
    // counts[s] = number of subsets of {1..k} with sum s (exact in a double up to 2^53).
    std::vector<double> counts(static_cast<std::size_t>(max_sum) + 1, 0.0);
    counts[0] = 1.0;
    for (int k = 1; k <= n; ++k)
        for (int s = max_sum; s >= k; --s)
            counts[static_cast<std::size_t>(s)] += counts[static_cast<std::size_t>(s - k)];
    double below = 0.0;
    for (int s = 0; s <= w; ++s) below += counts[static_cast<std::size_t>(s)];
    return below / std::ldexp(1.0, n);
}

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences) {
    WilcoxonResult r;
    r.n_pairs = static_cast<int>(differences.size());
    std::vector<double> d;
    for (double x : differences) {
        if (x == 0.0)
            ++r.n_zero;
        else
            d.push_back(x);
    }
    r.n = static_cast<int>(d.size());
    if (r.n == 0) {
        r.method = "none";
        return r;
    }
    std::vector<std::size_t> idx(d.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(),
              [&](std::size_t a, std::size_t b) { return std::fabs(d[a]) < std::fabs(d[b]); });
    std::vector<double> rank(d.size());
    double tie_term = 0.0;  // sum of t^3 - t over groups of tied |d|
    for (std::size_t i = 0; i < idx.size();) {
        std::size_t j = i;
        while (j + 1 < idx.size() && std::fabs(d[idx[j + 1]]) == std::fabs(d[idx[i]])) ++j;
        const double mid = 0.5 * static_cast<double>(i + j) + 1.0;
        for (std::size_t k = i; k <= j; ++k) rank[idx[k]] = mid;
        const double t = static_cast<double>(j - i + 1);
        if (t > 1) {
            r.ties = true;
            tie_term += t * t * t - t;
        }
        i = j + 1;
    }
    for (std::size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? r.w_plus : r.w_minus) += rank[i];

    const double n = r.n;
    if (!r.ties && r.n <= kWilcoxonExactMax) {
        r.method = "exact";
        // Untied ranks: both sums are integers; the null distribution is symmetric.
        const int w = static_cast<int>(std::lround(std::min(r.w_plus, r.w_minus)));
        r.p = std::min(1.0, 2.0 * wilcoxon_exact_cdf(r.n, w));
        return r;
    }
    r.method = "normal";
    const double mean = n * (n + 1) / 4.0;
    const double var = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0;
    if (var <= 0.0) {
        r.p = 1.0;
        return r;
    }
    const double dev = std::max(0.0, std::fabs(r.w_plus - mean) - 0.5);
    r.z = (r.w_plus >= mean ? dev : -dev) / std::sqrt(var);
    r.p = std::min(1.0, std::erfc(std::fabs(r.z) / std::sqrt(2.0)));
    return r;
}

}  // namespace iamatree::study
