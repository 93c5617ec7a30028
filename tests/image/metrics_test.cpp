// RMSE, PSNR, SSIM and FLIP (src/image/metrics.h, flip.h): perfect scores for identical images,
// symmetry, monotonicity as Gaussian noise grows, and closed-form cases.
#include "image/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "core/error.h"
#include "image/flip.h"

namespace iamatree::image {
namespace {

FloatImage make_image(int w, int h, const std::function<float(int, int, int)>& f) {
    FloatImage img{w, h, 3, std::vector<float>(static_cast<std::size_t>(w) * h * 3)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                img.pixels[(static_cast<std::size_t>(y) * w + x) * 3 + c] = f(x, y, c);
    return img;
}

FloatImage flat(int w, int h, float v) {
    return make_image(w, h, [v](int, int, int) { return v; });
}

// A test picture with edges, gradients and colour.
FloatImage scene_like(int w = 64, int h = 48) {
    return make_image(w, h, [](int x, int y, int c) {
        const float base = 0.2f + 0.6f * static_cast<float>(x) / 64.0f;
        const bool square = x > 20 && x < 40 && y > 12 && y < 30;
        return std::clamp(square ? 0.9f - 0.3f * c : base * (0.6f + 0.2f * c), 0.0f, 1.0f);
    });
}

// The same noise pattern scaled by sigma (one seed), so a larger sigma is strictly more noise.
FloatImage with_noise(const FloatImage& img, float sigma, bool clamp = true) {
    std::mt19937 rng(12345);
    std::normal_distribution<float> n(0.0f, 1.0f);
    FloatImage out = img;
    for (float& v : out.pixels) {
        v += sigma * n(rng);
        if (clamp) v = std::clamp(v, 0.0f, 1.0f);
    }
    return out;
}

TEST(Metrics, IdenticalImagesScorePerfectly) {
    const FloatImage a = scene_like();
    EXPECT_EQ(rmse(a, a), 0.0);
    EXPECT_EQ(psnr(a, a), std::numeric_limits<double>::infinity());
    EXPECT_NEAR(ssim(a, a), 1.0, 1e-12);
    EXPECT_EQ(flip(a, a, default_flip_ppd()).mean, 0.0);
    for (float e : flip(a, a, 30.0).error_map) EXPECT_EQ(e, 0.0f);
}

TEST(Metrics, SymmetricInTheirArguments) {
    const FloatImage a = scene_like(), b = with_noise(a, 0.05f);
    EXPECT_DOUBLE_EQ(rmse(a, b), rmse(b, a));
    EXPECT_DOUBLE_EQ(psnr(a, b), psnr(b, a));
    EXPECT_DOUBLE_EQ(ssim(a, b), ssim(b, a));
    // LDR-FLIP's colour (HyAB) and feature (|difference of magnitudes|) terms are symmetric too.
    EXPECT_NEAR(flip(a, b, default_flip_ppd()).mean, flip(b, a, default_flip_ppd()).mean, 1e-12);
}

TEST(Metrics, MonotoneAsGaussianNoiseGrows) {
    const FloatImage a = scene_like();
    double last_rmse = 0.0, last_psnr = std::numeric_limits<double>::infinity(), last_ssim = 1.0,
           last_flip = 0.0;
    for (float sigma : {0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f}) {
        const FloatImage b = with_noise(a, sigma);
        const double r = rmse(a, b), p = psnr(a, b), s = ssim(a, b);
        const double f = flip(a, b, default_flip_ppd()).mean;
        EXPECT_GT(r, last_rmse) << "sigma " << sigma;
        EXPECT_LT(p, last_psnr) << "sigma " << sigma;
        EXPECT_LT(s, last_ssim) << "sigma " << sigma;
        EXPECT_GT(f, last_flip) << "sigma " << sigma;
        last_rmse = r, last_psnr = p, last_ssim = s, last_flip = f;
    }
    EXPECT_GT(last_flip, 0.1);
    EXPECT_LT(last_ssim, 0.5);
}

TEST(Metrics, ConstantOffsetHasClosedForms) {
    const float mu = 0.5f, d = 0.1f;
    const FloatImage a = flat(32, 24, mu), b = flat(32, 24, mu + d);
    EXPECT_NEAR(rmse(a, b), d, 1e-6);
    EXPECT_NEAR(psnr(a, b), -20.0 * std::log10(d), 1e-4);
    EXPECT_NEAR(psnr(a, b, 2.0), 20.0 * std::log10(2.0 / d), 1e-4);
    // No variance: only the luminance term (2 mx my + C1) / (mx² + my² + C1) remains.
    const double x = mu, y = static_cast<double>(mu + d), c1 = 0.01 * 0.01;
    EXPECT_NEAR(ssim(a, b), (2 * x * y + c1) / (x * x + y * y + c1), 1e-6);
    // The same with L = 255 on the 8-bit scale: SSIM does not depend on the unit.
    const FloatImage a8 = flat(32, 24, mu * 255), b8 = flat(32, 24, (mu + d) * 255);
    EXPECT_NEAR(ssim(a8, b8, {255.0, GreyConversion::Rec601Luma}), ssim(a, b), 1e-7);
}

TEST(Metrics, SsimSeesStructureNotJustError) {
    // Same RMSE, different harm: a brightness shift keeps the structure (high SSIM), noise of
    // the same RMSE destroys it.
    const FloatImage a = scene_like();
    const FloatImage shifted =
        make_image(64, 48, [&](int x, int y, int c) { return a.at(x, y, c) + 0.05f; });
    const FloatImage noisy = with_noise(a, 0.05f, false);
    EXPECT_NEAR(rmse(a, shifted), rmse(a, noisy), 0.005);
    EXPECT_GT(ssim(a, shifted), 0.95);
    EXPECT_LT(ssim(a, noisy), 0.9);
}

TEST(Metrics, SsimGreyConversions) {
    const FloatImage red = flat(11, 11, 0.0f);
    FloatImage r = red;
    for (std::size_t i = 0; i < r.pixels.size(); i += 3) r.pixels[i] = 1.0f;
    EXPECT_NEAR(grey_image(r, GreyConversion::Rec601Luma).pixels[0], 0.299f, 1e-6f);
    EXPECT_NEAR(grey_image(r, GreyConversion::Rec709Luminance).pixels[0], 0.2126f, 1e-6f);
    EXPECT_THROW(ssim(flat(10, 40, 0.5f), flat(10, 40, 0.5f)), Error);
    EXPECT_NO_THROW(ssim(flat(11, 11, 0.5f), flat(11, 11, 0.5f)));
}

TEST(Flip, DefaultViewingSetupIs67PixelsPerDegree) {
    // 0.7 m from a 0.7 m wide 3840-pixel monitor: 0.7 · 3840 / 0.7 · π/180.
    EXPECT_NEAR(default_flip_ppd(), 3840.0 * M_PI / 180.0, 1e-9);
    EXPECT_NEAR(default_flip_ppd(), 67.02, 0.01);
    EXPECT_NEAR(pixels_per_degree(1.0, 0.5, 1920), 1920.0 * 2.0 * M_PI / 180.0, 1e-9);
}

TEST(Flip, FlatImagesGiveTheRemappedHyabColourError) {
    // Flat images have no features (the detectors' weights sum to 0 each side), so FLIP is the
    // colour term alone. Expected values computed by hand from the paper's formulas (sRGB ->
    // XYZ -> L*a*b*, Hunt, HyAB^0.7, remap with cmax = HyAB(green, blue)^0.7 = 41.276):
    //   black vs white: HyAB = 100, 100^0.7 = 25.12 > pc cmax -> 0.95 + ... = 0.96738
    //   sRGB grey 0.5 vs 0.6: 0.28501
    const FlipResult bw = flip(flat(24, 16, 0.0f), flat(24, 16, 1.0f), default_flip_ppd());
    EXPECT_NEAR(bw.mean, 0.96738, 1e-4);
    for (float e : bw.error_map) EXPECT_NEAR(e, 0.96738f, 1e-4f);
    EXPECT_NEAR(flip(flat(24, 16, 0.5f), flat(24, 16, 0.6f), 40.0).mean, 0.28501, 1e-4);
    // Values outside [0,1] are clamped (LDR-FLIP's input domain).
    EXPECT_NEAR(flip(flat(24, 16, -1.0f), flat(24, 16, 3.0f), 40.0).mean, 0.96738, 1e-4);
}

TEST(Flip, AMovedEdgeIsSeenWhereItMoved) {
    auto step = [](int edge) {
        return make_image(64, 16, [edge](int x, int, int) { return x < edge ? 0.1f : 0.9f; });
    };
    const FlipResult r = flip(step(30), step(34), default_flip_ppd());
    auto at = [&](int x, int y) { return r.error_map[static_cast<std::size_t>(y) * 64 + x]; };
    EXPECT_GT(at(32, 8), 0.5f);  // between the two edges: colour and edges differ
    EXPECT_EQ(at(2, 8), 0.0f);   // far left: same colour, no feature
    EXPECT_EQ(at(61, 8), 0.0f);  // far right
}

TEST(Metrics, AbsoluteDifferenceImage) {
    const FloatImage a = flat(4, 3, 0.25f), b = flat(4, 3, 0.75f);
    const FloatImage d = abs_difference(a, b);
    ASSERT_EQ(d.channels, 3);
    for (float v : d.pixels) EXPECT_FLOAT_EQ(v, 0.5f);
    EXPECT_EQ(abs_difference(b, a).pixels, d.pixels);
}

}  // namespace
}  // namespace iamatree::image
