// `iamatree render [SCENE]`: scene file -> simulation (once) -> per frame: FrameGeometry ->
// path tracer -> EXR (+ PNG through the view transform), each written atomically.
// Options and output naming: docs/CLI.md. The three steps live in render_plan.h (options ->
// scene, frames, animation), render_frame.h (one frame) and render_stats.h (--stats-json).
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "app/cli_choice.h"
#include "app/commands.h"
#include "app/frame_claim.h"
#include "app/frame_renderer.h"
#include "app/progress.h"
#include "app/render_frame.h"
#include "app/render_plan.h"
#include "app/render_stats.h"
#include "app/version.h"
#include "core/log.h"
#include "scene/frame_range.h"

namespace iamatree::app {
namespace {

int run_render(const RenderOptions& o) {
    const auto t_start = std::chrono::steady_clock::now();
    RenderPlan plan = plan_render(o, !o.list_frames);
    if (o.list_frames) {
        std::printf("%s\n", scene::format_frame_range(plan.frames).c_str());
        return 0;
    }
    // render.renderer: path tracer or raster (which skips its AOV pass when no EXR is written)
    FrameRenderer renderer(plan.scene, !plan.display_only);
    const FrameContext context{plan,
                               renderer,
                               plan.view,
                               resolve_progress_mode(o.progress),
                               o.progress_interval_s,
                               std::string("iamatree ") + kVersion,
                               process_command_line()};
    RunStats stats(o.stats_json, plan, renderer.describe(), context.software, context.command_line,
                   t_start);
    image::Film film;
    for (int f : plan.frames) {
        const FrameOutputs out = plan.outputs(f);
        // --claim: only the worker holding the frame's claim renders it; it is released when
        // this iteration ends (the frame has landed, or it was already current).
        ClaimHolder holder;
        const std::optional<FrameClaim> claim =
            o.claim ? FrameClaim::acquire(out.exr.empty() ? out.png : out.exr,
                                          o.claim_stale_after_s, &holder)
                    : std::nullopt;
        if (o.claim) {
            if (!claim) {
                std::printf("Claimed: frame %d by another worker (%s)\n", f,
                            holder.describe().c_str());
                std::fflush(stdout);
                stats.add_skipped();
                continue;
            }
        }
        if ((o.skip_existing || o.claim) && frame_is_current(plan, out)) {
            std::printf("Skipped: '%s' (whole, and current for this scene)\n",
                        (out.exr.empty() ? out.png : out.exr).c_str());
            std::fflush(stdout);
            stats.add_skipped();
            continue;
        }
        stats.add_frame(render_frame(context, f, film));
        stats.save();
    }
    stats.save();
    inform("rendered " + std::to_string(stats.rendered()) + " frame(s)" +
           (stats.skipped() ? ", skipped " + std::to_string(stats.skipped()) : "") + " in " +
           format_hms(stats.elapsed_s()));
    return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand(
        "render",
        "Path-trace frames of a scene (no SCENE: the paper's Figure 1, scenes/figure1.toml)");
    sub->add_option("scene", o->scene, "Scene file (TOML); default scenes/figure1.toml");
    sub->add_option("-f,--frames", o->frames,
                    "Frames: 12, 1-100, 1-100x2, 1-100:2, 1..40, 1-10y3, 1,5,10-20");
    sub->add_option("--spp", o->spp, "Samples per pixel (overrides render.spp)")
        ->check(CLI::Range(1, 1 << 20));
    sub->add_option("--noise-threshold", o->noise_threshold,
                    "Adaptive sampling: stop a pixel once its relative error × sqrt(luminance) is "
                    "below this "
                    "(overrides render.noise_threshold; 0 = off, --spp is then the maximum)")
        ->check(CLI::Range(0.0, 1.0));
    sub->add_option("--min-spp", o->min_spp,
                    "Adaptive sampling: samples before a pixel may stop (overrides "
                    "render.min_spp; 0 = auto, 16)")
        ->check(CLI::Range(0, 1 << 20));
    sub->add_option("--res", o->res, "Resolution WIDTHxHEIGHT (overrides render.width/height)");
    sub->add_option("--size", o->size,
                    "Print size WIDTHxHEIGHT in in, cm or mm (e.g. 3.5inx2in), with --dpi; instead "
                    "of --res");
    sub->add_option("--dpi", o->dpi,
                    "Resolution metadata in pixels per inch (PNG pHYs, TIFF, EXR xDensity); "
                    "overrides render.dpi")
        ->check(CLI::Range(1.0, 100000.0));
    sub->add_option("--depth", o->depth,
                    "Bits per channel of the PNG/TIFF: 8 or 16 (render.bit_depth)")
        ->check(CLI::IsMember({8, 16}));
    sub->add_option(
        "--crop", o->crop,
        "Crop window x0,x1,y0,y1 as fractions (pbrt's --cropwindow): only those pixels, "
        "as a smaller image (render.crop)");
    add_choice_option(
        *sub, "--film", o->film,
        "opaque (default) or transparent (alpha, sky and ground invisible, the ground "
        "a shadow catcher; render.film)");
    sub->add_option("-t,--threads,--nthreads", o->threads,
                    "Threads (0 = all; default: SLURM_CPUS_PER_TASK, else the cgroup quota / "
                    "affinity mask, else all cores)")
        ->check(CLI::Range(0, 4096));
    sub->add_option("--seed", o->seed, "Random seed (overrides render.seed)");
    sub->add_option("--shutter", o->shutter,
                    "Motion blur: shutter open for this fraction of a frame, 0 = sharp "
                    "(overrides camera.shutter)")
        ->check(CLI::Range(0.0, 1.0));
    sub->add_flag("--lock-seed", o->lock_seed,
                  "Same noise pattern on every frame (perception stimuli)");
    sub->add_option(
        "-o,--output", o->output,
        "Output pattern: out/a.####.exr (+ PNG beside), .png, .tif/.tiff; out/a.$F4.exr, "
        "out/a.%04d.exr; '//' = scene's directory");
    sub->add_option("--camera", o->camera,
                    "Camera shot: a [camera.shots.NAME] of the scene (sets camera.shot)");
    sub->add_option("-D,--define", o->defines,
                    "Override a scene value: -D render.spp=16 -D tree[0].seed=3")
        ->allow_extra_args(false);
    sub->add_flag("--skip-existing", o->skip_existing,
                  "Skip frames whose EXR exists with the same scene hash, spp and size");
    sub->add_flag("--claim", o->claim,
                  "Share the range with other workers: claim each frame with a <frame>.claim "
                  "file first, skip frames a live worker holds or that are current");
    sub->add_option("--claim-stale-after", o->claim_stale_after_s,
                    "A claim older than this many seconds is taken over (default 86400; a claim "
                    "of a dead process on this host is taken over at once)")
        ->check(CLI::PositiveNumber);
    sub->add_option("--stats-json", o->stats_json,
                    "Write run and per-frame statistics as JSON; %A %a %j = Slurm array job id, "
                    "task id, job id");
    sub->add_option("--chunk-size", o->chunk_size,
                    "Render only one chunk of N consecutive frames of the list (farm tasks)")
        ->check(CLI::Range(1, 1000000));
    sub->add_option("--chunk-index", o->chunk_index,
                    "Which chunk, from 0 (default SLURM_ARRAY_TASK_ID)")
        ->check(CLI::Range(0, 100000000));
    sub->add_option("--max-film-gib", o->limits.max_film_gib,
                    "Refuse films larger than this (GiB, estimated before simulating; default 4)")
        ->check(CLI::PositiveNumber);
    add_leaf_and_cache_limit_options(*sub, o->limits);
    sub->add_option("--cache", o->cache,
                    "Use a simulation cache (iamatree simulate -o) instead of simulating");
    add_progress_options(*sub, o->progress, o->progress_interval_s);
    add_choice_option(*sub, "--renderer", o->renderer,
                      "path (Embree path tracer; the scene's render.renderer by default) or "
                      "raster (OpenGL, the paper's look)");
    add_choice_option(*sub, "--gl-device", o->gl_device,
                      "Raster: llvmpipe (pinned, reproducible; default) or any GL device");
    add_choice_option(*sub, "--gl-backend", o->gl_backend,
                      "Raster: egl (EGL surfaceless; default) or osmesa");
    sub->add_flag("--list-frames", o->list_frames,
                  "Print the frames that would be rendered and exit");
    sub->callback([o, &exit_code] { exit_code = run_render(*o); });
}

}  // namespace iamatree::app
