#include "descriptors/finite_differences.h"

#include <algorithm>

#include "core/error.h"

namespace iamatree::descriptors {

void central_differences(const SeriesView& x, double dt, Kinematics& out) {
    IAT_CHECK(x.frames >= kMinAnalysisFrames && dt > 0.0);
    const int n = x.frames, p = x.points;
    out.frames = n;
    out.points = p;
    out.dt = dt;
    const std::size_t size = static_cast<std::size_t>(n) * p;
    out.v.resize(size);
    out.a.resize(size);
    out.j.resize(size);
    const double inv2dt = 1.0 / (2.0 * dt), invdt2 = 1.0 / (dt * dt),
                 inv2dt3 = 1.0 / (2.0 * dt * dt * dt);
    auto idx = [p](int k, int i) { return static_cast<std::size_t>(k) * p + i; };
    for (int k = 1; k <= n - 2; ++k)
        for (int i = 0; i < p; ++i) {
            const Vec3 &xm = x.at(k - 1, i), &x0 = x.at(k, i), &xp = x.at(k + 1, i);
            out.v[idx(k, i)] = (xp - xm) * inv2dt;             // (x(k+1) - x(k-1)) / 2Δt
            out.a[idx(k, i)] = (xp - 2.0 * x0 + xm) * invdt2;  // (x(k+1) - 2x(k) + x(k-1)) / Δt²
        }
    for (int k = 2; k <= n - 3; ++k)
        for (int i = 0; i < p; ++i)  // (x(k+2) - 2x(k+1) + 2x(k-1) - x(k-2)) / 2Δt³
            out.j[idx(k, i)] =
                (x.at(k + 2, i) - 2.0 * x.at(k + 1, i) + 2.0 * x.at(k - 1, i) - x.at(k - 2, i)) *
                inv2dt3;
    // Ends: nearest valid value.
    auto copy_frame = [&](std::vector<Vec3>& d, int to, int from) {
        std::copy_n(d.begin() + idx(from, 0), p, d.begin() + idx(to, 0));
    };
    copy_frame(out.v, 0, 1);
    copy_frame(out.v, n - 1, n - 2);
    copy_frame(out.a, 0, 1);
    copy_frame(out.a, n - 1, n - 2);
    for (int k : {0, 1}) copy_frame(out.j, k, 2);
    for (int k : {n - 2, n - 1}) copy_frame(out.j, k, n - 3);
}

}  // namespace iamatree::descriptors
