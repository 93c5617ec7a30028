// Path tracer micro/macro benchmarks (docs/PERFORMANCE.md, "Path tracer"):
//   BM_LeafBvhBuild/N/Q  per-frame leaf BVH rebuild of N leaves at quality Q (0 LOW, 1 MEDIUM,
//                      2 the renderer's automatic choice: HIGH up to kHighQualityMaxQuads)
//   BM_AnchorFrame     the anchor frame, 640×480, 16 spp, 2 threads; counter Mrays/s
//   BM_AnchorFrameMotionBlur/M  the anchor frame sharp and with a 180° shutter (branches at three
//                      instants, leaves moving), alternated; counter cpu_ratio = blurred / sharp.
//                      M = 0: moving; M = 1: the same time steps but nothing moves (the cost of
//                      Embree's motion-blur BVHs and primitives alone)
#include <benchmark/benchmark.h>

#include <ctime>
#include <optional>

#include "image/film.h"
#include "process_cpu.h"
#include "render/path/device.h"
#include "render/path/frame_scene.h"
#include "render/path/renderer.h"
#include "render_anchor_scene.h"

namespace iamatree {

static void BM_LeafBvhBuild(benchmark::State& state) {
    const scene::Scene s = bench::anchor_scene();
    scene::FrameGeometry g = bench::anchor_frame(static_cast<int>(state.range(0)));
    render::Device device;
    const std::optional<RTCBuildQuality> quality[3] = {RTC_BUILD_QUALITY_LOW,
                                                       RTC_BUILD_QUALITY_MEDIUM, std::nullopt};
    render::FrameScene fs(device, {}, quality[state.range(1)]);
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
    ->Args({10000, 2})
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

static void BM_AnchorFrameMotionBlur(benchmark::State& state) {
    const scene::Scene s = bench::anchor_scene();
    scene::FrameGeometry sharp = bench::anchor_frame();
    const bool still = state.range(0) == 1;
    if (still)  // in both frames: velocity also turns a leaf's quad
        for (auto& l : sharp.leaves) l.velocity = Vec3f(0.0f);
    // A 180° shutter at 25 fps: ±10 ms around the frame; the branch tips sway ±3 cm in it (a
    // lively moment of the captures), the leaves fall at their own velocities.
    scene::FrameGeometry blurred = sharp;
    blurred.shutter_open_s = sharp.time_s - 0.01;
    blurred.shutter_close_s = sharp.time_s + 0.01;
    for (float dx : {-0.03f, 0.0f, 0.03f}) {
        std::vector<scene::TreeGeometry> trees = sharp.trees;
        if (!still)
            for (auto& b : trees[0].branches) b.p1 += Vec3f(dx, 0.5f * dx, 0.0f);
        blurred.tree_steps.push_back(std::move(trees));
    }
    render::PathRenderer r(s);
    image::Film film;
    double sharp_cpu = 0.0, blur_cpu = 0.0;
    for (auto _ : state) {  // alternated, so the machine's drift hits both alike
        double t0 = bench::process_cpu_seconds();
        r.render(sharp, 0, film);
        sharp_cpu += bench::process_cpu_seconds() - t0;
        t0 = bench::process_cpu_seconds();
        r.render(blurred, 0, film);
        blur_cpu += bench::process_cpu_seconds() - t0;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["sharp_cpu_s"] = sharp_cpu / n;
    state.counters["blur_cpu_s"] = blur_cpu / n;
    state.counters["cpu_ratio"] = blur_cpu / sharp_cpu;
}
BENCHMARK(BM_AnchorFrameMotionBlur)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace iamatree
