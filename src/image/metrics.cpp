#include "image/metrics.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "image/convolve.h"

namespace iamatree::image {
namespace {

void check_same_rgb(const FloatImage& a, const FloatImage& b) {
    IAT_CHECK(a.channels == 3 && b.channels == 3);
    IAT_CHECK(a.width == b.width && a.height == b.height);
    IAT_CHECK(a.pixels.size() == b.pixels.size());
}

double mean_squared_error(const FloatImage& a, const FloatImage& b) {
    check_same_rgb(a, b);
    if (a.pixels.empty()) return 0.0;
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const double d = static_cast<double>(a.pixels[i]) - b.pixels[i];
        sum += d * d;
    }
    return sum / static_cast<double>(a.pixels.size());
}

detail::Plane to_plane(const FloatImage& grey) {
    detail::Plane p{grey.width, grey.height, {}};
    p.v.assign(grey.pixels.begin(), grey.pixels.end());
    return p;
}

detail::Plane product(const detail::Plane& a, const detail::Plane& b) {
    detail::Plane p{a.width, a.height, std::vector<double>(a.v.size())};
    for (std::size_t i = 0; i < a.v.size(); ++i) p.v[i] = a.v[i] * b.v[i];
    return p;
}

}  // namespace

double rmse(const FloatImage& a, const FloatImage& b) {
    return std::sqrt(mean_squared_error(a, b));
}

double psnr(const FloatImage& a, const FloatImage& b, double peak) {
    const double mse = mean_squared_error(a, b);
    if (mse == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(peak * peak / mse);
}

FloatImage grey_image(const FloatImage& rgb, GreyConversion grey) {
    IAT_CHECK(rgb.channels == 3);
    const bool luma = grey == GreyConversion::Rec601Luma;
    const double wr = luma ? 0.299 : 0.2126, wg = luma ? 0.587 : 0.7152, wb = luma ? 0.114 : 0.0722;
    FloatImage out{rgb.width, rgb.height, 1, {}};
    out.pixels.resize(static_cast<std::size_t>(rgb.width) * rgb.height);
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = static_cast<float>(wr * rgb.pixels[3 * i] + wg * rgb.pixels[3 * i + 1] +
                                           wb * rgb.pixels[3 * i + 2]);
    return out;
}

double ssim(const FloatImage& a, const FloatImage& b, const SsimOptions& options) {
    check_same_rgb(a, b);
    constexpr int window = 2 * kSsimWindowRadius + 1;
    if (a.width < window || a.height < window)
        throw_input_error("", 0,
                          "image of " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                              " is too small for SSIM (expected at least 11x11)");
    const detail::Plane x = to_plane(grey_image(a, options.grey));
    const detail::Plane y = to_plane(grey_image(b, options.grey));
    // Local statistics under the Gaussian window w: mu = w*x, sigma² = w*(x²) - mu², ...
    const std::vector<double> w = detail::gaussian_kernel(kSsimWindowRadius, kSsimSigma);
    auto blur = [&](const detail::Plane& p) {
        // Border pixels are never used below (only 'valid' windows), so the padding is moot.
        return detail::filter_separable(p, w, w);
    };
    const detail::Plane mu_x = blur(x), mu_y = blur(y);
    const detail::Plane xx = blur(product(x, x)), yy = blur(product(y, y)),
                        xy = blur(product(x, y));
    const double c1 = std::pow(0.01 * options.dynamic_range, 2);
    const double c2 = std::pow(0.03 * options.dynamic_range, 2);
    double sum = 0.0;
    long long count = 0;
    for (int j = kSsimWindowRadius; j < a.height - kSsimWindowRadius; ++j) {
        for (int i = kSsimWindowRadius; i < a.width - kSsimWindowRadius; ++i) {
            const std::size_t k = static_cast<std::size_t>(j) * a.width + i;
            const double mx = mu_x.v[k], my = mu_y.v[k];
            const double vx = xx.v[k] - mx * mx, vy = yy.v[k] - my * my, cxy = xy.v[k] - mx * my;
            // Eq. (13) of the paper: luminance, contrast and structure terms with alpha=beta=
            // gamma=1 and C3 = C2/2.
            sum += ((2.0 * mx * my + c1) * (2.0 * cxy + c2)) /
                   ((mx * mx + my * my + c1) * (vx + vy + c2));
            ++count;
        }
    }
    return sum / static_cast<double>(count);
}

FloatImage abs_difference(const FloatImage& a, const FloatImage& b) {
    check_same_rgb(a, b);
    FloatImage out{a.width, a.height, 3, std::vector<float>(a.pixels.size())};
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        out.pixels[i] = std::fabs(a.pixels[i] - b.pixels[i]);
    return out;
}

}  // namespace iamatree::image
