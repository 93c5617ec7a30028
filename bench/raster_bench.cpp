// Raster renderer benchmark (docs/PERFORMANCE.md, "Raster renderer"): frame 300 of
// scenes/figure1.toml (five trees, ~3300 leaves) at 1280×720 on Mesa llvmpipe with
// LP_NUM_THREADS=2, render + MSAA resolve + readback into a Film, per frame (the first frame,
// which pays llvmpipe's shader compilation, is drawn before timing starts).
//   BM_RasterFrame/4/2048/1  the configuration: 4× MSAA, 2048² sun shadow map, the
//                            N/Z/albedo AOV pass (the defaults, for an EXR + PNG)
//   BM_RasterFrame/4/2048/0  the same without the AOV pass (what a PNG-only render draws)
//   BM_RasterFrame/4/1024/1  a 1024² shadow map
//   BM_RasterFrame/4/0/1     4× MSAA, no shadows
//   BM_RasterFrame/1/0/1     no MSAA, no shadows
//   BM_RasterEmptyFrame/4/1  the floor anchor of the same run: the same camera, film and
//                            passes with nothing to draw (no trees, no ground): clears, resolve,
//                            sky, AOV clears and the readback of a 4× MSAA 1280×720 frame
// Counters: process_cpu_ms = CPU of all threads (llvmpipe's too) per frame, the figure that is
// comparable on a busy machine; readback_ms = resolve + sky + glReadPixels + Film fill (after
// glFinish).
// Command: LP_NUM_THREADS=2 build/release/bench/bench_raster
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <optional>

#include "image/film.h"
#include "pipeline/scene_animation.h"
#include "pipeline/scene_camera.h"
#include "process_cpu.h"
#include "render/raster/renderer.h"
#include "scene/scene.h"
#include "scene/tessellate.h"

namespace iamatree {
namespace {

struct Figure1 {
    scene::Scene scene;
    scene::FrameGeometry geometry;
};

const Figure1& figure1() {
    static const Figure1 f = [] {
        Figure1 out;
        out.scene = scene::load_scene(IAT_SOURCE_ROOT "/scenes/figure1.toml");
        pipeline::AnimationOptions options;
        options.fps = out.scene.render.fps;
        options.calibration_sets = out.scene.calibration_sets;
        const auto animation = pipeline::SceneAnimation::simulate(out.scene.trees, options);
        out.geometry = animation.frame_geometry(300);
        out.geometry.frame = 300;
        out.geometry.camera =
            pipeline::SceneCamera(out.scene, &animation, nullptr).at(300, out.geometry);
        return out;
    }();
    return f;
}

void run_frames(benchmark::State& state, const scene::Scene& scene,
                const scene::FrameGeometry& geometry, const render::RasterOptions& options) {
    setenv("LP_NUM_THREADS", "2", 0);  // before the first context: llvmpipe reads it once
    render::RasterRenderer renderer(scene, options);
    image::Film film;
    renderer.render(geometry, 300, film);  // warm-up: shader JIT, buffer allocation
    double readback_ms = 0.0;
    const double cpu0 = bench::process_cpu_seconds();
    for (auto _ : state) readback_ms += renderer.render(geometry, 300, film).readback_ms;
    const auto n = static_cast<double>(state.iterations());
    state.counters["readback_ms"] = readback_ms / n;
    // All threads (llvmpipe's included): the comparable figure on a busy machine.
    state.counters["process_cpu_ms"] = 1e3 * (bench::process_cpu_seconds() - cpu0) / n;
    state.counters["leaves"] = static_cast<double>(geometry.leaves.size());
}

render::RasterOptions options_of(const benchmark::State& state) {
    render::RasterOptions options;
    options.msaa = static_cast<int>(state.range(0));
    options.shadow_map = static_cast<int>(state.range(1));
    options.aovs = state.range(2) != 0;
    return options;
}

void BM_RasterFrame(benchmark::State& state) {
    const Figure1& f = figure1();
    run_frames(state, f.scene, f.geometry, options_of(state));
}
BENCHMARK(BM_RasterFrame)
    ->Args({4, 2048, 1})
    ->Args({4, 2048, 0})
    ->Args({4, 1024, 1})
    ->Args({4, 0, 1})
    ->Args({1, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

void BM_RasterEmptyFrame(benchmark::State& state) {
    const Figure1& f = figure1();
    scene::Scene empty = f.scene;
    empty.ground.enabled = false;
    scene::FrameGeometry nothing;
    nothing.frame = 300;
    nothing.camera = f.geometry.camera;
    render::RasterOptions options;
    options.msaa = static_cast<int>(state.range(0));
    options.aovs = state.range(1) != 0;
    run_frames(state, empty, nothing, options);
}
BENCHMARK(BM_RasterEmptyFrame)
    ->Args({4, 1})
    ->Args({4, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace iamatree
