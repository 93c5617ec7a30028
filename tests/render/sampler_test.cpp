// The sampler: pure function of its key, values in [0,1), each Sobol pair a (0,m,2)-net over a
// pixel's first 2^m samples, pairs and pixels decorrelated, white-noise dimensions beyond.
#include "render/path/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace iamatree::render {
namespace {

Vec2f pair_value(std::uint64_t pixel, std::uint64_t sample, std::uint32_t dim,
                 std::uint64_t frame = 7) {
    Sampler s(42, frame, pixel, sample);
    s.set_dimension(dim);
    return s.next2();
}

TEST(Sampler, IsAPureFunctionOfItsKey) {
    for (std::uint32_t d = 0; d < 40; d += 2) {
        EXPECT_EQ(pair_value(3, 5, d).x, pair_value(3, 5, d).x);
        EXPECT_EQ(pair_value(3, 5, d).y, pair_value(3, 5, d).y);
    }
    // Reading dimensions one at a time or in pairs, in any order, gives the same values.
    Sampler a(42, 7, 3, 5), b(42, 7, 3, 5);
    std::vector<float> fwd;
    for (std::uint32_t d = 0; d < 30; ++d) fwd.push_back(a.next());
    for (int d = 29; d >= 0; --d) {
        b.set_dimension(static_cast<std::uint32_t>(d));
        EXPECT_EQ(b.next(), fwd[static_cast<std::size_t>(d)]) << d;
    }
    EXPECT_NE(pair_value(3, 5, 0, 7).x, pair_value(3, 5, 0, 8).x);  // a new pattern per frame
}

TEST(Sampler, SecondDimensionTablesMatchTheDefinition) {
    for (std::uint32_t i :
         {0u, 1u, 2u, 3u, 255u, 256u, 65535u, 0x12345678u, 0xFFFFFFFFu, 0x80000001u})
        EXPECT_EQ(sobol::reversed_second_dimension(i),
                  sobol::reverse_bits(sobol::second_dimension(i)))
            << i;
    // The first points of the second dimension: 1/2, 3/4, 1/4, 3/8, ...
    EXPECT_EQ(sobol::second_dimension(1), 0x80000000u);
    EXPECT_EQ(sobol::second_dimension(2), 0xC0000000u);
    EXPECT_EQ(sobol::second_dimension(3), 0x40000000u);
}

TEST(Sampler, PerPixelSeedTableGivesTheSameValues) {
    const std::uint64_t key = Sampler::pixel_key(42, 7, 3);
    const SobolSeeds seeds(key);
    for (std::uint64_t k = 0; k < 40; ++k) {
        Sampler a(42, 7, 3, k), b(key, k, &seeds);
        for (int d = 0; d < 30; ++d) {
            if (d % 3 == 0) {
                const Vec2f va = a.next2(), vb = b.next2();
                ASSERT_EQ(va.x, vb.x);
                ASSERT_EQ(va.y, vb.y);
                ++d;
            } else {
                ASSERT_EQ(a.next(), b.next()) << k << " " << d;
            }
        }
    }
}

TEST(Sampler, FourPairsAtOnceAreTheSamplersPairs) {
    int checked = 0;
    for (std::uint64_t pixel : {0ull, 3ull, 1234567ull})
        for (std::uint64_t frame : {0ull, 7ull}) {
            const std::uint64_t key = Sampler::pixel_key(42, frame, pixel);
            const SobolSeeds seeds(key);
            // Up to the end of the 32-bit sequence and across it (the scalar fallback there).
            for (std::uint64_t first :
                 {0ull, 4ull, 13ull, 1000ull, 0xFFFFFFF0ull, 0xFFFFFFFDull, 0x100000000ull})
                for (std::uint32_t pair = 0; pair < SobolSeeds::kPairs; ++pair) {
                    float x[4], y[4];
                    std::uint32_t reversed[4];
                    sobol_pairs4(key, seeds, pair, first, x, y, reversed);
                    for (std::uint64_t j = 0; j < 4; ++j) {
                        ASSERT_EQ(reversed[j],
                                  sobol::reverse_bits(static_cast<std::uint32_t>(first + j)));
                        Sampler s(key, first + j, &seeds);
                        s.set_dimension(2 * pair);
                        const Vec2f v = s.next2();
                        ASSERT_EQ(x[j], v.x) << first << " " << pair << " " << j;
                        ASSERT_EQ(y[j], v.y) << first << " " << pair << " " << j;
                        ++checked;
                    }
                }
        }
    EXPECT_EQ(checked, 3 * 2 * 7 * static_cast<int>(SobolSeeds::kPairs) * 4);
}

TEST(Sampler, ValuesAreInTheUnitInterval) {
    for (std::uint64_t px = 0; px < 50; ++px)
        for (std::uint64_t k = 0; k < 64; ++k) {
            Sampler s(1, 0, px, k);
            for (int d = 0; d < 40; ++d) {
                const float v = s.next();
                ASSERT_GE(v, 0.0f);
                ASSERT_LT(v, 1.0f);
            }
        }
}

// Each of the 2^m elementary intervals of every shape (2^a × 2^(m-a)) holds exactly one point.
bool is_net(const std::vector<Vec2f>& pts, int m) {
    for (int a = 0; a <= m; ++a) {
        const int nx = 1 << a, ny = 1 << (m - a);
        std::set<int> cells;
        for (const Vec2f& p : pts)
            cells.insert(static_cast<int>(p.x * static_cast<float>(nx)) * ny +
                         static_cast<int>(p.y * static_cast<float>(ny)));
        if (cells.size() != pts.size()) return false;
    }
    return true;
}

TEST(Sampler, EverySobolPairIsA02NetOverThePixelsFirstPowerOfTwoSamples) {
    for (std::uint64_t px : {0ull, 1ull, 977ull, 123456ull})
        for (std::uint32_t d = 0; d < kSobolDims; d += 2)
            for (int m : {2, 4, 6}) {
                std::vector<Vec2f> pts;
                for (std::uint64_t k = 0; k < (1u << m); ++k) pts.push_back(pair_value(px, k, d));
                EXPECT_TRUE(is_net(pts, m)) << "pixel " << px << " dim " << d << " m " << m;
            }
}

TEST(Sampler, PairsAndPixelsAreDecorrelated) {
    // Pearson correlation between the film x of a sample and the first coordinate of each other
    // pair (same pixel, same sample), and between neighbouring pixels, over many pixels.
    constexpr int kPixels = 4000, kSpp = 16;
    for (std::uint32_t d = 2; d < 40; d += 2) {
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        int n = 0;
        for (std::uint64_t px = 0; px < kPixels; ++px)
            for (std::uint64_t k = 0; k < kSpp; ++k) {
                const double x = pair_value(px, k, 0).x, y = pair_value(px, k, d).x;
                sx += x;
                sy += y;
                sxx += x * x;
                syy += y * y;
                sxy += x * y;
                ++n;
            }
        const double cov = sxy / n - sx / n * sy / n;
        const double r = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
        EXPECT_LT(std::fabs(r), 0.03) << "dim " << d;
    }
    double diff = 0.0;
    for (std::uint64_t px = 0; px < kPixels; ++px)
        diff += std::fabs(pair_value(px, 0, 0).x - pair_value(px + 1, 0, 0).x);
    EXPECT_NEAR(diff / kPixels, 1.0 / 3.0, 0.02);  // E|U - V| for independent uniforms
}

TEST(Sampler, MeanOfAFunctionConvergesFasterThanRandom) {
    // ∫∫ soft-shadow-like step f(x, y) = [x + y < 0.8] over the unit square = 0.32: with 64
    // stratified samples per pixel the per-pixel error is far below 1/sqrt(64) random noise.
    double sq = 0.0;
    constexpr int kPixels = 2000;
    for (std::uint64_t px = 0; px < kPixels; ++px) {
        double sum = 0.0;
        for (std::uint64_t k = 0; k < 64; ++k) {
            const Vec2f u = pair_value(px, k, 4);
            sum += u.x + u.y < 0.8f ? 1.0 : 0.0;
        }
        const double e = sum / 64.0 - 0.32;
        sq += e * e;
    }
    const double rmse = std::sqrt(sq / kPixels);
    const double random_rmse = std::sqrt(0.32 * 0.68 / 64.0);  // 0.058
    EXPECT_LT(rmse, 0.4 * random_rmse);
}

}  // namespace
}  // namespace iamatree::render
