// The anchor frame (bench/render_anchor_scene.h) rendered by our path tracer at a chosen sample
// count and seed, for bench/noise_at_equal_time.sh (high-spp references and equal-time images).
// A 1-spp warm-up first (first-touch allocations, TBB start-up), then one timed frame.
//   usage: anchor_spp OUT.exr SPP SEED [NOISE_THRESHOLD [MIN_SPP]]
// (a threshold > 0: adaptive sampling with SPP as the maximum, render.noise_threshold)
// Prints one line: "spp N seed S render_s X cpu_s Y mrays_per_s Z mean_spp M".
#include <cstdio>
#include <cstdlib>
#include <string>

#include "image/exr_writer.h"
#include "process_cpu.h"
#include "render/path/renderer.h"
#include "render_anchor_scene.h"

int main(int argc, char** argv) {
    using namespace iamatree;
    if (argc < 4 || argc > 6) {
        std::fprintf(stderr, "usage: anchor_spp OUT.exr SPP SEED [NOISE_THRESHOLD [MIN_SPP]]\n");
        return 2;
    }
    const std::string out = argv[1];
    const int spp = std::atoi(argv[2]);
    const long long seed = std::atoll(argv[3]);
    const double threshold = argc > 4 ? std::atof(argv[4]) : 0.0;
    const int min_spp = argc > 5 ? std::atoi(argv[5]) : 0;
    if (spp < 1 || seed < 0) {
        std::fprintf(stderr, "anchor_spp: SPP must be >= 1 and SEED >= 0\n");
        return 2;
    }
    try {
        scene::Scene s = bench::anchor_scene();
        const scene::FrameGeometry g = bench::anchor_frame();
        image::Film film;
        {
            scene::Scene warm = s;
            warm.render.spp = 1;
            render::PathRenderer r(warm);
            r.render(g, 0, film);
        }
        s.render.spp = spp;
        s.render.seed = static_cast<std::uint64_t>(seed);
        s.render.noise_threshold = threshold;
        s.render.min_spp = min_spp;
        render::PathRenderer r(s);
        const double cpu0 = bench::process_cpu_seconds();
        const render::RenderStats st = r.render(g, 0, film);
        const double cpu = bench::process_cpu_seconds() - cpu0;
        std::printf("spp %d seed %lld render_s %.3f cpu_s %.3f mrays_per_s %.3f mean_spp %.2f\n",
                    spp, seed, st.render_s, cpu, st.mrays_per_s, st.mean_spp);
        image::ExrMetadata md = r.metadata(0, st);
        md.software = "iamatree bench anchor_spp";
        image::write_exr(film, out, md);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "anchor_spp: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
