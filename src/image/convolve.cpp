#include "image/convolve.h"

#include <cmath>

#include "core/error.h"

namespace iamatree::image::detail {
namespace {

// Index of the pixel a tap at `i` reads, for a row or column of n pixels: the nearest one.
int border_index(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }

// One 1D pass along x (horizontal = true) or y. Taps inside the image are read directly; only
// the pixels within r of an edge pay for border_index.
Plane filter_1d(const Plane& in, const std::vector<double>& k, bool horizontal) {
    IAT_CHECK(k.size() % 2 == 1);
    const int r = static_cast<int>(k.size() / 2);
    const int n = horizontal ? in.width : in.height;  // pixels along the pass
    const std::ptrdiff_t step = horizontal ? 1 : in.width;
    Plane out{in.width, in.height, std::vector<double>(in.v.size(), 0.0)};
    for (int y = 0; y < in.height; ++y) {
        for (int x = 0; x < in.width; ++x) {
            const int i0 = horizontal ? x : y;  // position along the pass
            const std::size_t centre = static_cast<std::size_t>(y) * in.width + x;
            double sum = 0.0;
            if (i0 - r >= 0 && i0 + r < n) {
                const double* p = in.v.data() + centre - r * step;
                for (int i = 0; i <= 2 * r; ++i)
                    sum += k[static_cast<std::size_t>(i)] * p[i * step];
            } else {
                for (int i = -r; i <= r; ++i) {
                    const int j = border_index(i0 + i, n);
                    sum += k[static_cast<std::size_t>(i + r)] *
                           (horizontal ? in.at(j, y) : in.at(x, j));
                }
            }
            out.v[centre] = sum;
        }
    }
    return out;
}

}  // namespace

Plane filter_separable(const Plane& in, const std::vector<double>& kx,
                       const std::vector<double>& ky) {
    return filter_1d(filter_1d(in, kx, true), ky, false);
}

std::vector<double> gaussian_kernel(int radius, double sigma) {
    std::vector<double> k(static_cast<std::size_t>(2 * radius + 1));
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) {
        k[static_cast<std::size_t>(i + radius)] = std::exp(-(i * i) / (2.0 * sigma * sigma));
        sum += k[static_cast<std::size_t>(i + radius)];
    }
    for (double& w : k) w /= sum;
    return k;
}

}  // namespace iamatree::image::detail
