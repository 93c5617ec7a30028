// The side-by-side anchor (docs/PERFORMANCE.md, "Path tracer"): writes the anchor frame as
// Embree XML + .ecs (app/exporters.cpp, the `iamatree export` code) into DIR, renders the same
// frame with our path tracer (2 threads) and prints the stats; bench/render_anchor.sh then runs
// Embree's pathtracer tutorial on the .ecs in the same run.
//   usage: render_anchor DIR
#include <sys/resource.h>

#include <cstdio>
#include <string>

#include "app/exporters.h"
#include "image/exr_writer.h"
#include "image/png_writer.h"
#include "render/path/renderer.h"
#include "render_anchor_scene.h"

namespace {
double cpu_seconds() {  // user + system time of the whole process (all threads)
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
    using namespace iamatree;
    if (argc != 2) {
        std::fprintf(stderr, "usage: render_anchor DIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    try {
        const scene::Scene s = bench::anchor_scene();
        const scene::FrameGeometry g = bench::anchor_frame();
        app::export_embree_xml(s, g, scene::TessellationOptions{}, dir, "anchor");
        render::PathRenderer r(s);
        image::Film film;
        r.render(g, 0, film);  // warm-up (first-touch allocations, TBB start-up)
        double best = 1e30;
        render::RenderStats best_stats;
        const double cpu0 = cpu_seconds();
        for (int i = 0; i < 3; ++i) {
            const render::RenderStats st = r.render(g, 0, film);
            if (st.render_s < best) {
                best = st.render_s;
                best_stats = st;
            }
        }
        const double cpu_per_frame = (cpu_seconds() - cpu0) / 3.0;
        std::printf("iamatree: %dx%d %d spp, %zu leaves, 2 threads: render %.3f s (best of 3), CPU %.3f s/frame, "
                    "%.2f Mrays/s, %llu rays, BVH %.2f ms, non-finite %llu\n",
                    s.render.width, s.render.height, s.render.spp, g.leaves.size(), best_stats.render_s, cpu_per_frame,
                    best_stats.mrays_per_s, static_cast<unsigned long long>(best_stats.rays), best_stats.bvh_build_ms,
                    static_cast<unsigned long long>(best_stats.nonfinite_samples));
        image::ExrMetadata md = r.metadata(0, best_stats);
        md.software = "iamatree bench render_anchor";
        image::write_exr(film, dir + "/anchor_iamatree.exr", md);
        image::write_png(film, dir + "/anchor_iamatree.png", image::ViewTransform{});
    } catch (const std::exception& e) {
        std::fprintf(stderr, "render_anchor: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
