// Cost of the leaf colour path: leaf_albedo is called at every leaf birth.
#include <benchmark/benchmark.h>

#include "color/gamut.h"
#include "color/leaf_palette.h"
#include "color/munsell_convert.h"

namespace {
using namespace iamatree;
using namespace iamatree::color;

// Deterministic scatter over the control square (golden-ratio sequences).
inline double frac(double x) { return x - static_cast<long>(x); }

void BM_LeafAlbedoLut(benchmark::State& state) {
    const LeafPalette p = default_leaf_palette();
    long i = 0;
    for (auto _ : state) {
        ++i;
        benchmark::DoNotOptimize(
            leaf_albedo(p, frac(i * 0.6180339887498949), frac(i * 0.7548776662466927)));
    }
}
BENCHMARK(BM_LeafAlbedoLut);

void BM_LeafAlbedoExact(benchmark::State& state) {
    const LeafPalette p = default_leaf_palette();
    long i = 0;
    for (auto _ : state) {
        ++i;
        benchmark::DoNotOptimize(
            leaf_albedo_exact(p, frac(i * 0.6180339887498949), frac(i * 0.7548776662466927)));
    }
}
BENCHMARK(BM_LeafAlbedoExact);

void BM_MunsellToLinear(benchmark::State& state) {
    long i = 0;
    for (auto _ : state) {
        ++i;
        benchmark::DoNotOptimize(
            munsell_to_linear_srgb(frac(i * 0.618) * 100.0, 1.0 + frac(i * 0.7548) * 8.0, 6.0));
    }
}
BENCHMARK(BM_MunsellToLinear);

void BM_BuildDefaultLut(benchmark::State& state) {
    for (auto _ : state) {
        LeafPalette p;
        build_leaf_lut(p);
        benchmark::DoNotOptimize(p.lut);
    }
}
BENCHMARK(BM_BuildDefaultLut)->Unit(benchmark::kMillisecond);

}  // namespace
