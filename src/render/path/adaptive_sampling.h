#pragma once
// Per-pixel stopping rule of adaptive sampling (render.noise_threshold, docs/RENDERING.md).
// A pixel's samples are summarised by Welford's running mean and M2 of their luminance; the pixel
// stops at a check point once the standard error of its mean is at most threshold × sqrt(mean):
// the relative error threshold / sqrt(mean), i.e. the threshold itself at luminance 1, looser
// for darker pixels. (Cycles' adaptive sampling divides by sqrt(I) too.) Measured on
// figure1.toml: the purely relative rule (stderr ≤ threshold × mean) sent the samples to dark
// pixels and gave no gain at equal cost; this one gives 10–20 % less error (docs/PERFORMANCE.md).
// The decision depends only on the pixel's own samples (keyed by pixel and sample index in
// sampler.h), so it is the same for any thread count, tile order or schedule.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/math.h"
#include "render/path/shading_math.h"

namespace iamatree::render {

// min_spp = 0 means this many samples (capped at spp) before the first check.
inline constexpr int kAutoMinSpp = 16;

inline int resolve_min_spp(int min_spp, int spp) {
    return std::clamp(min_spp > 0 ? min_spp : kAutoMinSpp, 1, std::max(spp, 1));
}

class PixelConvergence {
public:
    void add(const Vec3f& radiance) {  // Rec.709 luminance of one accepted sample
        const double y = luminance(radiance);
        ++m_n;
        const double d = y - m_mean;
        m_mean += d / static_cast<double>(m_n);
        m_m2 += d * (y - m_mean);
    }
    // Standard error of the mean luminance, sqrt(var / n) with the sample variance
    // var = M2 / (n - 1), against threshold × sqrt(mean). A black pixel (mean and variance 0) has
    // converged; a pixel with fewer than two accepted samples has not.
    bool converged(double threshold) const {
        if (m_n < 2) return false;
        const double var_of_mean = m_m2 / (static_cast<double>(m_n - 1) * static_cast<double>(m_n));
        return var_of_mean <= threshold * threshold * std::max(m_mean, 0.0);
    }
    std::int64_t count() const { return m_n; }

private:
    std::int64_t m_n = 0;
    double m_mean = 0.0, m_m2 = 0.0;
};

}  // namespace iamatree::render
