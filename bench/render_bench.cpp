// Path tracer micro/macro benchmarks (docs/PERFORMANCE.md, "Path tracer"):
//   BM_LeafBvhBuild/N/Q  per-frame leaf BVH rebuild of N leaves at quality Q (0 LOW, 1 MEDIUM)
//   BM_AnchorFrame     the anchor frame, 640×480, 16 spp, 2 threads; counter Mrays/s
#include <benchmark/benchmark.h>

#include <ctime>

#include "image/film.h"
#include "render/path/device.h"
#include "render/path/frame_scene.h"
#include "render/path/renderer.h"
#include "render_anchor_scene.h"

namespace iamatree {

static void BM_LeafBvhBuild(benchmark::State& state) {
    const scene::Scene s = bench::anchor_scene();
    scene::FrameGeometry g = bench::anchor_frame(static_cast<int>(state.range(0)));
    render::Device device;
    render::FrameScene fs(device, {},
                          state.range(1) ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_LOW);
    render::PartMaterials pm;
    pm.bark = {0};
    pm.leaf = {0};
    pm.leaf_mask = {-1};
    fs.update(g, s.camera, pm, 0.0f, 20.0f);
    double leaves_ms = 0.0;
    int frame = 0;
    const auto cpu0 = std::clock();
    for (auto _ : state) {
        for (auto& l : g.leaves) l.position.z -= 0.001f;  // leaves move every frame
        const auto t = fs.update(g, s.camera, pm, 0.0f, 20.0f);
        leaves_ms += t.build_ms;
        ++frame;
    }
    state.counters["leaf_bvh_ms"] = leaves_ms / frame;  // wall
    state.counters["process_cpu_ms"] =
        1e3 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / frame;
}
// Args: leaves, quality (0 = LOW, 1 = MEDIUM, the renderer's choice).
BENCHMARK(BM_LeafBvhBuild)
    ->Args({5000, 1})
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->Unit(benchmark::kMillisecond);

static void BM_AnchorFrame(benchmark::State& state) {
    const scene::Scene s = bench::anchor_scene();
    const scene::FrameGeometry g = bench::anchor_frame();
    render::PathRenderer r(s);
    image::Film film;
    double rays = 0.0, secs = 0.0;
    for (auto _ : state) {
        const render::RenderStats st = r.render(g, 0, film);
        rays += static_cast<double>(st.rays);
        secs += st.render_s;
    }
    state.counters["Mrays/s"] = rays / secs * 1e-6;
    state.counters["render_s"] = secs / static_cast<double>(state.iterations());
}
BENCHMARK(BM_AnchorFrame)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace iamatree
