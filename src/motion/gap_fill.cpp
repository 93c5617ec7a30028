#include "motion/gap_fill.h"

#include <algorithm>
#include <cmath>

namespace iamatree::motion {
namespace {

bool valid(const Vec3& p) { return !std::isnan(p.x) && !std::isnan(p.y) && !std::isnan(p.z); }

}  // namespace

int fill_gaps(std::vector<Vec3>& positions, int frames, int points, int max_gap_frames) {
    if (max_gap_frames <= 0) return 0;
    int filled = 0;
    auto at = [&](int f, int p) -> Vec3& { return positions[static_cast<std::size_t>(f) * points + p]; };
    for (int p = 0; p < points; ++p) {
        int f = 0;
        while (f < frames) {
            if (valid(at(f, p))) {
                ++f;
                continue;
            }
            const int gap_begin = f;
            while (f < frames && !valid(at(f, p))) ++f;
            const int a = gap_begin - 1;  // last valid before
            const int b = f;              // first valid after
            const int len = b - gap_begin;
            if (a < 0 || b >= frames || len > max_gap_frames) continue;
            const Vec3 pa = at(a, p), pb = at(b, p);
            const double span = b - a;
            // Tangents (per frame) from the neighbouring valid samples, else the chord:
            // cubic Hermite with C1 continuity at both ends of the gap. Second-order one-sided
            // differences, m_a = (3 p[a] - 4 p[a-1] + p[a-2]) / 2, keep quadratics exact.
            const Vec3 chord = (pb - pa) / span;
            auto ok = [&](int i) { return i >= 0 && i < frames && valid(at(i, p)); };
            const Vec3 ma = ok(a - 1) && ok(a - 2) ? (3.0 * pa - 4.0 * at(a - 1, p) + at(a - 2, p)) / 2.0
                            : ok(a - 1)            ? pa - at(a - 1, p)
                                                   : chord;
            const Vec3 mb = ok(b + 1) && ok(b + 2) ? (-3.0 * pb + 4.0 * at(b + 1, p) - at(b + 2, p)) / 2.0
                            : ok(b + 1)            ? at(b + 1, p) - pb
                                                   : chord;
            for (int g = gap_begin; g < b; ++g) {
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
    std::vector<GapStats> out;
    for (int p = 0; p < points; ++p) {
        GapStats s;
        s.point = p;
        int run = 0;
        for (int f = 0; f <= frames; ++f) {
            const bool missing = f < frames && !valid(positions[static_cast<std::size_t>(f) * points + p]);
            if (missing) {
                ++run;
                ++s.missing_frames;
            } else if (run > 0) {
                ++s.count;
                s.longest_frames = std::max(s.longest_frames, run);
                run = 0;
            }
        }
        if (s.count > 0) out.push_back(s);
    }
    return out;
}

}  // namespace iamatree::motion
