// Cost of the metrics of `iamatree compare` on one 640x360 frame pair (the compare job:
// 120 frames at 640x360). RMSE, a single pass over the pixels, is the anchor the others are
// given as ratios of (docs/PERFORMANCE.md ## compare).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "image/flip.h"
#include "image/metrics.h"

namespace {
using namespace iamatree::image;

constexpr int kWidth = 640, kHeight = 360;

// A frame-like picture (sky, horizon, a few dark trunks) and a noisy copy of it.
FloatImage picture(float noise, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> n(0.0f, 1.0f);
    FloatImage img{kWidth, kHeight, 3, {}};
    img.pixels.reserve(static_cast<std::size_t>(kWidth) * kHeight * 3);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int c = 0; c < 3; ++c) {
                float v = y < kHeight / 2 ? 0.75f + 0.05f * c : 0.35f;
                if (x % 128 > 60 && x % 128 < 68 && y > kHeight / 3) v = 0.2f - 0.05f * c;
                img.pixels.push_back(std::clamp(v + noise * n(rng), 0.0f, 1.0f));
            }
    return img;
}

const FloatImage& reference() {
    static const FloatImage img = picture(0.0f, 1);
    return img;
}
const FloatImage& test() {
    static const FloatImage img = picture(0.05f, 2);
    return img;
}

void BM_Rmse(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(rmse(reference(), test()));
}
BENCHMARK(BM_Rmse)->Unit(benchmark::kMillisecond);

void BM_Psnr(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(psnr(reference(), test()));
}
BENCHMARK(BM_Psnr)->Unit(benchmark::kMillisecond);

void BM_Ssim(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(ssim(reference(), test()));
}
BENCHMARK(BM_Ssim)->Unit(benchmark::kMillisecond);

void BM_Flip(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(flip(reference(), test(), default_flip_ppd()).mean);
}
BENCHMARK(BM_Flip)->Unit(benchmark::kMillisecond);

}  // namespace
