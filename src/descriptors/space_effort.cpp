#include "descriptors/space_effort.h"

#include <cmath>
#include <limits>

namespace iamatree::descriptors {

void space_effort(const SeriesView& x, const JointSet& joints, int T, WindowAlign align,
                  SpaceScratch& s, std::vector<double>& out) {
    const int n = x.frames, p = joints.size();
    out.resize(static_cast<std::size_t>(n));
    s.cumulative.resize(static_cast<std::size_t>(n) * p);
    s.nan_prefix.resize(static_cast<std::size_t>(n) + 1);
    // cum(k, q) = Σ_{k'=1}^{k} ‖x(k') − x(k'−1)‖ so L over [k0, k1] = cum(k1) − cum(k0).
    // NaN segments count as 0 here; windows touching a NaN frame are NaN via nan_prefix.
    s.nan_prefix[0] = 0;
    for (int k = 0; k < n; ++k) {
        bool gap = false;
        for (int q = 0; q < p; ++q) {
            const int i = joints.index[q];
            const Vec3& xk = x.at(k, i);
            gap |= std::isnan(xk.x + xk.y + xk.z);
            double seg = k > 0 ? glm::length(xk - x.at(k - 1, i)) : 0.0;
            if (std::isnan(seg)) seg = 0.0;
            const std::size_t c = static_cast<std::size_t>(k) * p + q;
            s.cumulative[c] = (k > 0 ? s.cumulative[c - p] : 0.0) + seg;
        }
        s.nan_prefix[k + 1] = s.nan_prefix[k] + (gap ? 1 : 0);
    }
    for (int k = 0; k < n; ++k) {
        const FrameRange w = window_range(k, T, align, 0, n - 1);
        if (s.nan_prefix[w.hi + 1] - s.nan_prefix[w.lo] > 0) {
            out[static_cast<std::size_t>(k)] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        const double* c_lo = &s.cumulative[static_cast<std::size_t>(w.lo) * p];
        const double* c_hi = &s.cumulative[static_cast<std::size_t>(w.hi) * p];
        double sum = 0.0;
        for (int q = 0; q < p; ++q) {
            const int i = joints.index[q];
            const double len = c_hi[q] - c_lo[q];                            // L_i
            const double disp = glm::length(x.at(w.hi, i) - x.at(w.lo, i));  // D_i
            sum += joints.alpha[q] * (len + kSpaceEpsilon_m) / (disp + kSpaceEpsilon_m);
        }
        out[static_cast<std::size_t>(k)] = sum;
    }
}

}  // namespace iamatree::descriptors
