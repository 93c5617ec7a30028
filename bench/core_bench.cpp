// Counter-based RNG cost: one keyed stream per (pixel, sample) is created in the render loop.
#include <benchmark/benchmark.h>

#include "core/rng.h"

static void BM_RngForKeyAndDraw(benchmark::State& state) {
    std::uint64_t i = 0;
    for (auto _ : state) {
        auto r = iamatree::Rng::for_key(1, iamatree::RngPurpose::Render, i++, 7, 3);
        benchmark::DoNotOptimize(r.uniform_float());
    }
}
BENCHMARK(BM_RngForKeyAndDraw);
