// Filter importance sampling: the offsets' histogram is the filter's shape, inside its support.
#include "render/path/filter_sampler.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace iamatree::render {
namespace {

void expect_histogram_follows_filter(image::FilterKind kind, float radius) {
    image::Filter f;
    f.kind = kind;
    f.radius = radius;
    const FilterSampler sampler(f);
    constexpr int kBins = 30, kSamples = 300000;
    std::vector<double> hist(kBins, 0.0);
    for (int i = 0; i < kSamples; ++i) {
        const float u =
            (static_cast<float>(i) + 0.5f) / kSamples;  // stratified: no noise to speak of
        const float x = sampler.sample(u);
        ASSERT_GE(x, -radius);
        ASSERT_LT(x, radius);
        const int b = std::min(kBins - 1, static_cast<int>((x + radius) / (2.0f * radius) * kBins));
        hist[static_cast<std::size_t>(b)] += 1.0;
    }
    // Expected mass per bin: ∫ w over the bin / ∫ w over the support (midpoint rule, fine grid).
    std::vector<double> expect(kBins, 0.0);
    double total = 0.0;
    constexpr int kSub = 200;
    for (int b = 0; b < kBins; ++b)
        for (int k = 0; k < kSub; ++k) {
            const float x =
                -radius + 2.0f * radius * (static_cast<float>(b) + (k + 0.5f) / kSub) / kBins;
            expect[static_cast<std::size_t>(b)] += f.evaluate_1d(x);
        }
    for (double e : expect) total += e;
    for (int b = 0; b < kBins; ++b)
        EXPECT_NEAR(hist[static_cast<std::size_t>(b)] / kSamples,
                    expect[static_cast<std::size_t>(b)] / total, 2e-4)
            << enum_name(kind) << " bin " << b;
}

TEST(FilterSampler, OffsetsAreDistributedLikeTheFilter) {
    expect_histogram_follows_filter(image::FilterKind::BlackmanHarris, 1.5f);
    expect_histogram_follows_filter(image::FilterKind::Gaussian, 1.5f);
    expect_histogram_follows_filter(image::FilterKind::Triangle, 1.0f);
    expect_histogram_follows_filter(image::FilterKind::Box, 0.5f);
}

TEST(FilterSampler, FourAtOnceGiveTheSameBits) {
    for (image::FilterKind kind : {image::FilterKind::BlackmanHarris, image::FilterKind::Box}) {
        image::Filter f;
        f.kind = kind;
        const FilterSampler sampler(f);
        std::vector<float> u;
        for (int i = 0; i < (1 << 14); ++i) u.push_back(static_cast<float>(i) / (1 << 14));
        u.push_back(0.5f);
        u.push_back(std::nextafter(0.5f, 0.0f));
        u.push_back(std::nextafter(1.0f, 0.0f));
        while (u.size() % 4) u.push_back(0.0f);
        for (std::size_t i = 0; i < u.size(); i += 4) {
            float out[4];
            sampler.sample4(&u[i], out);
            for (std::size_t j = 0; j < 4; ++j)
                ASSERT_EQ(std::bit_cast<std::uint32_t>(out[j]),
                          std::bit_cast<std::uint32_t>(sampler.sample(u[i + j])))
                    << u[i + j];
        }
    }
}

TEST(FilterSampler, IsMonotoneAndSymmetric) {
    image::Filter f;  // Blackman-Harris 1.5 px
    const FilterSampler sampler(f);
    float prev = -2.0f;
    for (int i = 0; i < 4096; ++i) {
        const float x = sampler.sample(static_cast<float>(i) / 4096.0f);
        EXPECT_GE(x, prev) << i;
        prev = x;
    }
    EXPECT_NEAR(sampler.sample(0.25f), -sampler.sample(0.75f), 1e-6f);
}

}  // namespace
}  // namespace iamatree::render
