#pragma once
// Private to src/image/: separable 2D filtering of one image plane, used by the image metrics
// (SSIM's Gaussian window, FLIP's contrast-sensitivity and feature filters). Every kernel the
// metrics need is a sum of products k(x)·k(y), so a horizontal then a vertical 1D pass is exact
// and costs 2(2r+1) taps per pixel instead of (2r+1)².
#include <vector>

namespace iamatree::image::detail {

// One channel, row 0 at the top: value(x, y) = v[y * width + x].
struct Plane {
    int width = 0, height = 0;
    std::vector<double> v;
    double at(int x, int y) const { return v[static_cast<std::size_t>(y) * width + x]; }
};

// out(x, y) = sum_{i,j} kx[i] ky[j] in(x + i - rx, y + j - ry), rx = kx.size()/2 (odd sizes):
// a correlation; it equals the convolution for the symmetric kernels, and for the antisymmetric
// edge kernel only flips the sign, which the metrics take the magnitude of. A tap outside the
// image reads the nearest edge pixel ('replicate' padding).
Plane filter_separable(const Plane& in, const std::vector<double>& kx,
                       const std::vector<double>& ky);

// Samples of exp(-x² / (2 sigma²)) for x = -radius..radius, normalised to sum to 1.
std::vector<double> gaussian_kernel(int radius, double sigma);

}  // namespace iamatree::image::detail
