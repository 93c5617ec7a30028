#include "descriptors/windows.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace iamatree::descriptors {

FrameRange window_range(int k, int T, WindowAlign align, int kmin, int kmax) {
    int lo, hi;
    if (align == WindowAlign::Trailing) {
        lo = k - T + 1;
        hi = k;
    } else {
        lo = k - T / 2;
        hi = k + (T + 1) / 2 - 1;
    }
    lo = std::clamp(lo, kmin, kmax);
    hi = std::clamp(hi, kmin, kmax);
    return {lo, hi};
}

void windowed_mean(const std::vector<double>& per_frame, int T, WindowAlign align, int kmin,
                   int kmax, WindowScratch& s, std::vector<double>& out) {
    const int n = static_cast<int>(per_frame.size());
    out.resize(n);
    // Prefix sums with NaNs counted separately, so one gap does not poison every later window.
    s.prefix.resize(n + 1);
    s.nan_prefix.resize(n + 1);
    s.prefix[0] = 0.0;
    s.nan_prefix[0] = 0;
    for (int k = 0; k < n; ++k) {
        const double x = per_frame[k];
        const bool bad = std::isnan(x);
        s.prefix[k + 1] = s.prefix[k] + (bad ? 0.0 : x);
        s.nan_prefix[k + 1] = s.nan_prefix[k] + (bad ? 1 : 0);
    }
    for (int k = 0; k < n; ++k) {
        const FrameRange w = window_range(k, T, align, kmin, kmax);
        if (s.nan_prefix[w.hi + 1] - s.nan_prefix[w.lo] > 0) {
            out[k] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        // Summing the window directly for short windows keeps the result independent of the
        // magnitude of everything before it (no cancellation in prefix differences).
        if (w.size() <= 32) {
            double sum = 0.0;
            for (int q = w.lo; q <= w.hi; ++q) sum += per_frame[q];
            out[k] = sum / w.size();
        } else {
            out[k] = (s.prefix[w.hi + 1] - s.prefix[w.lo]) / w.size();
        }
    }
}

void windowed_max(const std::vector<double>& per_frame, int T, WindowAlign align, int kmin,
                  int kmax, std::vector<double>& out) {
    const int n = static_cast<int>(per_frame.size());
    out.resize(n);
    for (int k = 0; k < n; ++k) {
        const FrameRange w = window_range(k, T, align, kmin, kmax);
        double m = -std::numeric_limits<double>::infinity();
        for (int q = w.lo; q <= w.hi; ++q) {
            const double x = per_frame[q];
            if (std::isnan(x)) {
                m = x;
                break;
            }
            m = std::max(m, x);
        }
        out[k] = m;
    }
}

}  // namespace iamatree::descriptors
