// The side-by-side anchor (docs/PERFORMANCE.md, "Path tracer"): writes the anchor frame as
// Embree XML + .ecs (app/exporters.cpp, the `iamatree export` code) into DIR, renders the same
// frame with our path tracer (2 threads) and prints the stats; bench/render_anchor.sh then runs
// Embree's pathtracer tutorial on the .ecs in the same run.
//   usage: render_anchor DIR [--spp N] [--res WxH] [--frames N] [--sky auto|nee|bsdf] [--stem NAME]
//                            [--threads N]
//   (--spp: e.g. a high-spp reference for noise measurements; --res: e.g. a small frame for
//   callgrind instruction counts, which do not depend on the machine's load; --frames: timed frames
//   after the warm-up; --sky: the renderer's sky sampling strategy; --stem: output image names;
//   --threads: 1 gives a CPU time free of TBB workers spinning between tiles, the figure to
//   compare two builds by on a loaded machine; the anchor itself is 2 threads)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "export/exporters.h"
#include "image/exr_writer.h"
#include "image/png_writer.h"
#include "process_cpu.h"
#include "render/path/renderer.h"
#include "render_anchor_scene.h"

int main(int argc, char** argv) {
    using namespace iamatree;
    auto usage = [] {
        std::fprintf(stderr,
                     "usage: render_anchor DIR [--spp N] [--res WxH] [--frames N] [--sky "
                     "auto|nee|bsdf] [--stem NAME] [--threads N]\n");
        return 2;
    };
    if (argc < 2) return usage();
    const std::string dir = argv[1];
    int spp = 0, frames = 3, width = 0, height = 0, threads = 0;
    std::string stem = "anchor_iamatree";
    render::RendererOptions options;
    for (int i = 2; i < argc; i += 2) {
        if (i + 1 >= argc) return usage();
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--spp")
            spp = std::atoi(value.c_str());
        else if (key == "--frames")
            frames = std::atoi(value.c_str());
        else if (key == "--res" && std::sscanf(value.c_str(), "%dx%d", &width, &height) == 2 &&
                 width > 0 && height > 0) {
        } else if (key == "--threads" && (threads = std::atoi(value.c_str())) > 0) {
        } else if (key == "--stem")
            stem = value;
        else if (key == "--sky" && value == "auto")
            options.sky_sampling = render::SkySampling::Auto;
        else if (key == "--sky" && value == "nee")
            options.sky_sampling = render::SkySampling::Nee;
        else if (key == "--sky" && value == "bsdf")
            options.sky_sampling = render::SkySampling::Bsdf;
        else
            return usage();
    }
    if (frames < 1) return usage();
    try {
        scene::Scene s = bench::anchor_scene();
        if (spp > 0) s.render.spp = spp;
        if (threads > 0) s.render.threads = threads;
        if (width > 0) {
            s.render.width = width;
            s.render.height = height;
        }
        const scene::FrameGeometry g = bench::anchor_frame();
        exporter::export_embree_xml(s, g, scene::TessellationOptions{}, dir, "anchor");
        exporter::export_obj(s, g, scene::TessellationOptions{}, dir,
                             "anchor");  // for bench/cycles_anchor.sh
        render::PathRenderer r(s, options);
        image::Film film;
        r.render(g, 0, film);  // warm-up (first-touch allocations, TBB start-up)
        double best = 1e30;
        render::RenderStats best_stats;
        const double cpu0 = bench::process_cpu_seconds();
        for (int i = 0; i < frames; ++i) {
            const render::RenderStats st = r.render(g, 0, film);
            if (st.render_s < best) {
                best = st.render_s;
                best_stats = st;
            }
        }
        const double cpu_per_frame = (bench::process_cpu_seconds() - cpu0) / frames;
        std::printf(
            "iamatree: %dx%d %d spp, %zu leaves, %d threads: render %.3f s (best of %d), CPU %.3f "
            "s/frame, "
            "%.2f Mrays/s, %llu rays, BVH %.2f ms, non-finite %llu\n",
            s.render.width, s.render.height, s.render.spp, g.leaves.size(), s.render.threads,
            best_stats.render_s, frames, cpu_per_frame, best_stats.mrays_per_s,
            static_cast<unsigned long long>(best_stats.rays), best_stats.bvh_build_ms,
            static_cast<unsigned long long>(best_stats.nonfinite_samples));
        image::ExrMetadata md = r.metadata(0, best_stats);
        md.software = "iamatree bench render_anchor";
        image::write_exr(film, dir + "/" + stem + ".exr", md);
        image::write_png(film, dir + "/" + stem + ".png", image::ViewTransform{});
    } catch (const std::exception& e) {
        std::fprintf(stderr, "render_anchor: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
