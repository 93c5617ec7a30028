// Noise of an image against a reference of the same frame by the same renderer
// (bench/noise_at_equal_time.sh): RMSE over every pixel and the R,G,B channels, and that RMSE
// relative to the reference's mean (R+G+B)/3.
//   usage: image_rmse TEST REF [--8bit]
// --8bit first maps both images the way Embree's pathtracer tutorial writes its .ppm: linear
// (no sRGB curve), clamped to [0, 1], 8 bits by truncation (255·x rounded down); .ppm inputs
// already are that, so this compares like with like. Without it, float values as stored.
// Prints: "rmse X mean_ref M rel_rmse R pixels N white W rel_rmse_nowhite Q": W = pixels that are
// white-saturated (R, G and B all >= 1) in either image -- in 8 bits, the fireflies of a renderer
// that hits the sun by BSDF sampling alone stay saturated at any affordable spp, so its own
// reference does not converge there --, Q = the relative RMSE over the other pixels.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "image/image_reader.h"

namespace {
float channel(const iamatree::image::FloatImage& img, std::size_t pixel, int c) {
    return img.pixels[pixel * static_cast<std::size_t>(img.channels) + static_cast<std::size_t>(c)];
}
double to_8bit(double v) {
    const double c = std::fmin(std::fmax(v, 0.0), 1.0);
    return std::floor(255.0 * c + 1e-3) / 255.0;  // +1e-3: k/255 read back from a .ppm stays k
}
}  // namespace

int main(int argc, char** argv) {
    using namespace iamatree;
    const bool eight = argc == 4 && std::strcmp(argv[3], "--8bit") == 0;
    if (argc != 3 && !eight) {
        std::fprintf(stderr, "usage: image_rmse TEST REF [--8bit]\n");
        return 2;
    }
    try {
        const image::FloatImage a = image::read_float_image(argv[1]);
        const image::FloatImage b = image::read_float_image(argv[2]);
        if (a.width != b.width || a.height != b.height || a.channels < 3 || b.channels < 3) {
            std::fprintf(stderr,
                         "image_rmse: %s and %s differ in size or have fewer than 3 channels\n",
                         argv[1], argv[2]);
            return 2;
        }
        const std::size_t n =
            static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
        double se = 0.0, sum_ref = 0.0, se_nw = 0.0, sum_ref_nw = 0.0;
        std::size_t white = 0;
        for (std::size_t p = 0; p < n; ++p) {
            double x[3], y[3];
            for (int c = 0; c < 3; ++c) {
                x[c] = channel(a, p, c);
                y[c] = channel(b, p, c);
                if (eight) {
                    x[c] = to_8bit(x[c]);
                    y[c] = to_8bit(y[c]);
                }
            }
            const bool is_white = (x[0] >= 1.0 && x[1] >= 1.0 && x[2] >= 1.0) ||
                                  (y[0] >= 1.0 && y[1] >= 1.0 && y[2] >= 1.0);
            white += is_white ? 1 : 0;
            for (int c = 0; c < 3; ++c) {
                const double d2 = (x[c] - y[c]) * (x[c] - y[c]);
                se += d2;
                sum_ref += y[c];
                if (!is_white) {
                    se_nw += d2;
                    sum_ref_nw += y[c];
                }
            }
        }
        const double rmse = std::sqrt(se / (3.0 * static_cast<double>(n)));
        const double mean = sum_ref / (3.0 * static_cast<double>(n));
        const double kept = 3.0 * static_cast<double>(n - white);
        const double rel_nw =
            kept > 0 && sum_ref_nw > 0 ? std::sqrt(se_nw / kept) / (sum_ref_nw / kept) : 0.0;
        std::printf(
            "rmse %.6f mean_ref %.6f rel_rmse %.5f pixels %zu white %zu rel_rmse_nowhite %.5f\n",
            rmse, mean, mean > 0 ? rmse / mean : 0.0, n, white, rel_nw);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "image_rmse: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
