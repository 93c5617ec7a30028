#include "descriptors/shape_directional.h"

#include <cmath>
#include <limits>

namespace iamatree::descriptors {

void shape_directional(const Kinematics& kin, const JointSet& joints, int block_frames,
                       ShapeScratch& s, std::vector<double>& out) {
    const int n = kin.frames, p = joints.size();
    const int B = block_frames < 1 ? 1 : block_frames;
    const int blocks = (n + B - 1) / B;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.ratio.resize(static_cast<std::size_t>(blocks) * p);
    s.block.resize(static_cast<std::size_t>(blocks));
    s.centre.resize(static_cast<std::size_t>(blocks));
    out.resize(static_cast<std::size_t>(n));
    constexpr double kMinSpeed3 = kShapeMinSpeed_mps * kShapeMinSpeed_mps * kShapeMinSpeed_mps;
    constexpr double kSlow = -1.0;  // marker: too slow, fill from a neighbour block below
    for (int b = 0; b < blocks; ++b) {
        const int k0 = b * B, k1 = std::min(n, k0 + B);  // [k0, k1)
        s.centre[static_cast<std::size_t>(b)] = k0 + 0.5 * (k1 - k0 - 1);
        for (int q = 0; q < p; ++q) {
            const int i = joints.index[q];
            double num = 0.0, den = 0.0;
            for (int k = k0; k < k1; ++k) {
                const Vec3 &v = kin.vel(k, i), &a = kin.acc(k, i);
                const double speed = glm::length(v);
                num += glm::length(glm::cross(v, a));  // ‖v × a‖
                den += speed * speed * speed;          // ‖v‖³
            }
            double r;
            if (std::isnan(num) || std::isnan(den))
                r = nan;
            else if (den < kMinSpeed3 * (k1 - k0))
                r = kSlow;
            else
                r = num / den;
            s.ratio[static_cast<std::size_t>(b) * p + q] = r;
        }
    }
    // Slow blocks: previous valid ratio of that joint; leading slow blocks: first valid ratio.
    for (int q = 0; q < p; ++q) {
        double first = 0.0;
        for (int b = 0; b < blocks; ++b) {
            const double r = s.ratio[static_cast<std::size_t>(b) * p + q];
            if (r != kSlow && !std::isnan(r)) {
                first = r;
                break;
            }
        }
        double prev = first;
        for (int b = 0; b < blocks; ++b) {
            double& r = s.ratio[static_cast<std::size_t>(b) * p + q];
            if (r == kSlow)
                r = prev;
            else if (!std::isnan(r))
                prev = r;
        }
    }
    for (int b = 0; b < blocks; ++b) {
        double sd = 0.0;  // Σ_i α_i ratio_i
        for (int q = 0; q < p; ++q)
            sd += joints.alpha[q] * s.ratio[static_cast<std::size_t>(b) * p + q];
        s.block[static_cast<std::size_t>(b)] = sd;
    }
    // Linear interpolation between block centres, constant beyond the first/last centre.
    int b = 0;
    for (int k = 0; k < n; ++k) {
        while (b + 1 < blocks && s.centre[static_cast<std::size_t>(b) + 1] <= k) ++b;
        const double c0 = s.centre[static_cast<std::size_t>(b)];
        if (k <= c0 || b + 1 >= blocks) {
            out[static_cast<std::size_t>(k)] = s.block[static_cast<std::size_t>(b)];
            continue;
        }
        const double c1 = s.centre[static_cast<std::size_t>(b) + 1];
        const double t = (k - c0) / (c1 - c0);
        const double y0 = s.block[static_cast<std::size_t>(b)],
                     y1 = s.block[static_cast<std::size_t>(b) + 1];
        out[static_cast<std::size_t>(k)] = y0 + t * (y1 - y0);
    }
}

}  // namespace iamatree::descriptors
