#include "motion/gap_fill.h"

#include <algorithm>
#include <cmath>

namespace iamatree::motion {
namespace {

bool valid(const Vec3& p) { return !std::isnan(p.x) && !std::isnan(p.y) && !std::isnan(p.z); }

}  // namespace

// Both functions scan frame-major (the storage order) with per-point state, so a 10 MB capture
// is one sequential pass; only the samples around an actual gap are revisited.
int fill_gaps(std::vector<Vec3>& positions, int frames, int points, int max_gap_frames) {
    if (max_gap_frames <= 0 || points <= 0) return 0;
    int filled = 0;
    auto at = [&](int f, int p) -> Vec3& {
        return positions[static_cast<std::size_t>(f) * points + p];
    };
    auto ok = [&](int f, int p) { return f >= 0 && f < frames && valid(at(f, p)); };
    // last_valid[p]: the last valid frame seen for point p (-1 = none yet).
    std::vector<int> last_valid(static_cast<std::size_t>(points), -1);
    for (int f = 0; f < frames; ++f) {
        Vec3* row = &positions[static_cast<std::size_t>(f) * points];
        for (int p = 0; p < points; ++p) {
            if (!valid(row[p])) continue;
            const int a = last_valid[p];
            last_valid[p] = f;
            const int len = f - a - 1;
            if (a < 0 || len <= 0 || len > max_gap_frames) continue;
            // Gap (a, b): fill by cubic Hermite between pa and pb. Tangents (per frame) from the
            // neighbouring valid samples, else the chord: C1 continuity at both ends. Second-order
            // one-sided differences, m_a = (3 p[a] - 4 p[a-1] + p[a-2]) / 2, keep quadratics exact.
            const int b = f;
            const Vec3 pa = at(a, p), pb = at(b, p);
            const double span = b - a;
            const Vec3 chord = (pb - pa) / span;
            const Vec3 ma = ok(a - 1, p) && ok(a - 2, p)
                                ? (3.0 * pa - 4.0 * at(a - 1, p) + at(a - 2, p)) / 2.0
                            : ok(a - 1, p) ? pa - at(a - 1, p)
                                           : chord;
            const Vec3 mb = ok(b + 1, p) && ok(b + 2, p)
                                ? (-3.0 * pb + 4.0 * at(b + 1, p) - at(b + 2, p)) / 2.0
                            : ok(b + 1, p) ? at(b + 1, p) - pb
                                           : chord;
            for (int g = a + 1; g < b; ++g) {
                const double t = (g - a) / span;
                const double t2 = t * t, t3 = t2 * t;
                // H(t) = h00 pa + h10 span ma + h01 pb + h11 span mb
                const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
                const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
                at(g, p) = h00 * pa + h10 * span * ma + h01 * pb + h11 * span * mb;
                ++filled;
            }
        }
    }
    return filled;
}

std::vector<GapStats> gap_stats(const std::vector<Vec3>& positions, int frames, int points) {
    std::vector<GapStats> stats(static_cast<std::size_t>(std::max(points, 0)));
    std::vector<int> run(stats.size(), 0);
    for (int f = 0; f <= frames; ++f) {
        for (int p = 0; p < points; ++p) {
            const bool missing =
                f < frames && !valid(positions[static_cast<std::size_t>(f) * points + p]);
            GapStats& s = stats[p];
            if (missing) {
                ++run[p];
                ++s.missing_frames;
            } else if (run[p] > 0) {
                ++s.count;
                s.longest_frames = std::max(s.longest_frames, run[p]);
                run[p] = 0;
            }
        }
    }
    std::vector<GapStats> out;
    for (int p = 0; p < points; ++p)
        if (stats[p].count > 0) {
            stats[p].point = p;
            out.push_back(stats[p]);
        }
    return out;
}

}  // namespace iamatree::motion
