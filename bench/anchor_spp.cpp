// The anchor frame (bench/render_anchor_scene.h) rendered by our path tracer at a chosen sample
// count and seed, for bench/noise_at_equal_time.sh (high-spp references and equal-time images).
// A 1-spp warm-up first (first-touch allocations, TBB start-up), then one timed frame.
//   usage: anchor_spp OUT.exr SPP SEED
// Prints one line: "spp N seed S render_s X cpu_s Y mrays_per_s Z".
#include <cstdio>
#include <cstdlib>
#include <string>

#include "image/exr_writer.h"
#include "process_cpu.h"
#include "render/path/renderer.h"
#include "render_anchor_scene.h"

int main(int argc, char** argv) {
    using namespace iamatree;
    if (argc != 4) {
        std::fprintf(stderr, "usage: anchor_spp OUT.exr SPP SEED\n");
        return 2;
    }
    const std::string out = argv[1];
    const int spp = std::atoi(argv[2]);
    const long long seed = std::atoll(argv[3]);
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
        render::PathRenderer r(s);
        const double cpu0 = bench::process_cpu_seconds();
        const render::RenderStats st = r.render(g, 0, film);
        const double cpu = bench::process_cpu_seconds() - cpu0;
        std::printf("spp %d seed %lld render_s %.3f cpu_s %.3f mrays_per_s %.3f\n", spp, seed,
                    st.render_s, cpu, st.mrays_per_s);
        image::ExrMetadata md = r.metadata(0, st);
        md.software = "iamatree bench anchor_spp";
        image::write_exr(film, out, md);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "anchor_spp: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
