// `iamatree render [SCENE]`: scene file -> simulation (once) -> per frame: FrameGeometry ->
// path tracer -> EXR (+ PNG through the view transform), each written atomically.
// Options and output naming: docs/CLI.md.
#include <OpenImageIO/imageio.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands.h"
#include "app/frame_renderer.h"
#include "app/progress.h"
#include "app/render_common.h"
#include "app/version.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "image/exr_writer.h"
#include "image/png_writer.h"
#include "image/view_transform.h"
#include "pipeline/scene_animation.h"
#include "scene/frame_range.h"
#include "scene/output_pattern.h"
#include "scene/scene.h"
#include "scene/tessellate.h"

namespace fs = std::filesystem;

namespace iamatree::app {
namespace {

struct RenderOptions {
    std::string scene;
    std::string frames, res, output, stats_json, progress = "auto", cache;
    std::optional<int> spp, threads;
    std::optional<std::uint64_t> seed;
    std::string renderer, gl_device, gl_backend;  // empty = the scene's render.* value
    bool lock_seed = false, skip_existing = false, list_frames = false;
    double progress_interval_s = 10.0;
    std::vector<std::string> defines;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The overrides the options stand for, after the user's own -D (so options win).
std::vector<std::string> option_defines(const RenderOptions& o) {
    std::vector<std::string> d = o.defines;
    if (!o.frames.empty()) d.push_back("render.frames=" + toml_quote(o.frames));
    if (o.spp) d.push_back("render.spp=" + std::to_string(*o.spp));
    if (o.threads) d.push_back("render.threads=" + std::to_string(*o.threads));
    if (o.seed) d.push_back("render.seed=" + std::to_string(*o.seed));
    if (o.lock_seed) d.push_back("render.lock_seed=true");
    if (!o.renderer.empty()) d.push_back("render.renderer=" + toml_quote(o.renderer));
    if (!o.gl_device.empty()) d.push_back("render.gl_device=" + toml_quote(o.gl_device));
    if (!o.gl_backend.empty()) d.push_back("render.gl_backend=" + toml_quote(o.gl_backend));
    if (!o.output.empty()) d.push_back("output=" + toml_quote(o.output));
    if (!o.res.empty()) {
        unsigned w = 0, h = 0;
        char tail = 0;
        if (std::sscanf(o.res.c_str(), "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0 ||
            w > 16384 || h > 16384)
            throw_input_error(
                "", 0,
                "--res '" + o.res + "': expected WIDTHxHEIGHT, e.g. 1280x720 (1 to 16384 each)");
        d.push_back("render.width=" + std::to_string(w));
        d.push_back("render.height=" + std::to_string(h));
    }
    // On a Slurm allocation, default to the CPUs granted rather than every core of the node.
    if (!o.threads) {
        if (const char* s = std::getenv("SLURM_CPUS_PER_TASK"); s && std::atoi(s) > 0)
            d.push_back(std::string("render.threads=") + std::to_string(std::atoi(s)));
    }
    return d;
}

// A finished frame from an earlier run of the same scene and sample count.
bool valid_existing(const std::string& exr, const scene::Scene& scene) {
    std::error_code ec;
    if (!fs::is_regular_file(exr, ec)) return false;
    auto in = OIIO::ImageInput::open(exr);
    if (!in) return false;
    const OIIO::ImageSpec& spec = in->spec();
    const bool raster = scene.render.renderer == "raster";  // its samplesPerPixel = MSAA samples
    const std::string renderer = spec.get_string_attribute("renderer", "path");
    const bool same = spec.get_string_attribute("sceneHash") == scene.hash &&
                      renderer == scene.render.renderer &&
                      spec.get_int_attribute("samplesPerPixel", -1) ==
                          (raster ? scene.render.msaa : scene.render.spp) &&
                      spec.width == scene.render.width && spec.height == scene.render.height;
    in->close();
    return same;
}

int run_render(const RenderOptions& o) {
    const auto t_start = std::chrono::steady_clock::now();
    const std::string scene_path = o.scene.empty() ? default_scene_path() : o.scene;
    const std::vector<std::string> defines = option_defines(o);
    scene::Scene scene = scene::load_scene(scene_path, defines);
    const double load_s = seconds_since(t_start);

    // Frames: the scene's (or --frames) range; none given -> the middle of the performance.
    std::vector<int> frames;
    if (!scene.render.frames.empty())
        frames = scene::parse_frame_range(scene.render.frames, "frames");
    std::string pattern = scene.output;
    const bool png_only = fs::path(pattern).extension() == ".png";
    auto outputs = [&](int f) {
        const std::string main = scene::expand_output_pattern(pattern, f);
        return std::make_pair(png_only ? std::string() : main,
                              png_only ? main : scene::replace_extension(main, ".png"));
    };

    if (o.list_frames && !frames.empty()) {
        std::printf("%s\n", scene::format_frame_range(frames).c_str());
        return 0;
    }

    // Simulate once (or read a cache) — every frame of a chunk comes from the same animation,
    // so frames do not depend on where a farm splits the range.
    const auto t_sim = std::chrono::steady_clock::now();
    std::optional<pipeline::SceneAnimation> animation;
    if (!o.cache.empty()) {
        animation = pipeline::SceneAnimation::read_cache(o.cache);
    } else if (!scene.trees.empty()) {
        inform("simulating " + std::to_string(scene.trees.size()) + " tree(s) of " + scene.file);
        animation = pipeline::SceneAnimation::simulate(scene.trees, {scene.render.fps});
    }
    const double simulate_s = seconds_since(t_sim);
    const int frame_count = animation ? animation->frame_count() : 0;
    if (frames.empty()) frames = {frame_count > 0 ? frame_count / 2 : 0};
    if (o.list_frames) {
        std::printf("%s\n", scene::format_frame_range(frames).c_str());
        return 0;
    }
    if (animation) {
        for (int f : frames)
            if (f < 0 || f >= frame_count)
                throw_input_error(scene.file, 0,
                                  "frame " + std::to_string(f) +
                                      " is outside the animation (frames 0-" +
                                      std::to_string(frame_count - 1) + " at " +
                                      std::to_string(scene.render.fps) + " fps)");
    }
    if (frames.size() > 1 && !scene::has_frame_token(pattern))
        pattern = scene::with_frame_token(pattern);

    FrameRenderer renderer(scene);  // render.renderer: path tracer or raster
    const image::ViewTransform view{image::view_from_name(scene.render.view),
                                    scene.render.exposure_ev};
    const ProgressMode mode = progress_mode_from_name(o.progress);
    const std::string software = std::string("iamatree ") + kVersion;
    const std::string command_line = process_command_line();

    nlohmann::json stats = {
        {"software", software},
        {"command_line", command_line},
        {"scene", scene.file},
        {"scene_hash", scene.hash},
        {"seed", scene.render.seed},
        {"lock_seed", scene.render.lock_seed},
        {"threads", scene.render.threads},
        {"spp", scene.render.spp},
        {"resolution", {scene.render.width, scene.render.height}},
        {"frames_requested", scene::format_frame_range(frames)},
        {"time_s", {{"load", load_s}, {"simulate", simulate_s}}},
        {"frames", nlohmann::json::array()},
    };
    stats.update(renderer.describe());  // renderer name, Embree config or GL strings
    auto save_stats = [&] {
        if (o.stats_json.empty()) return;
        stats["peak_rss_mb"] = peak_rss_mb();
        stats["time_s"]["total"] = seconds_since(t_start);
        write_file_atomically(o.stats_json, stats.dump(2) + "\n");
    };

    image::Film film;
    int rendered = 0, skipped = 0;
    for (int f : frames) {
        const auto [exr, png] = outputs(f);
        if (o.skip_existing && !exr.empty() && valid_existing(exr, scene)) {
            std::printf("Skipped: '%s' (already rendered with this scene and spp)\n", exr.c_str());
            std::fflush(stdout);
            ++skipped;
            continue;
        }
        scene::FrameGeometry geometry;
        if (animation) geometry = animation->frame_geometry(f);
        geometry.frame = f;
        scene::assign_materials(scene, geometry);

        FrameProgress progress(mode, f, scene.render.spp, o.progress_interval_s);
        const auto t_frame = std::chrono::steady_clock::now();
        const FrameRenderer::Frame rs = renderer.render(
            geometry, f, film, [&progress](double fraction) { progress.update(fraction); });
        progress.update(1.0);
        progress.finish();

        const auto t_write = std::chrono::steady_clock::now();
        if (!exr.empty()) {
            image::ExrMetadata meta = renderer.metadata(f);
            meta.software = software;
            meta.command_line = command_line;
            meta.extra.emplace_back("sceneHash", scene.hash);
            meta.extra.emplace_back("sceneFile", scene.file);
            meta.extra.emplace_back("viewTransform", view.describe());
            image::write_exr(film, exr, meta);
            std::printf("Saved: '%s'\n", exr.c_str());
        }
        image::write_png(film, png, view, software);
        std::printf("Saved: '%s'\n", png.c_str());
        const double write_s = seconds_since(t_write);
        const double frame_s = seconds_since(t_frame);
        std::printf("Fra:%d | Time:%s (%.2f s) | %s | %zu leaves\n", f, format_hms(frame_s).c_str(),
                    frame_s, rs.summary.c_str(), geometry.leaves.size());
        std::fflush(stdout);
        nlohmann::json frame_stats = {{"frame", f},         {"exr", exr},
                                      {"png", png},         {"leaves", geometry.leaves.size()},
                                      {"write_s", write_s}, {"frame_s", frame_s}};
        frame_stats.update(rs.stats);
        stats["frames"].push_back(frame_stats);
        ++rendered;
        save_stats();
    }
    save_stats();
    inform("rendered " + std::to_string(rendered) + " frame(s)" +
           (skipped ? ", skipped " + std::to_string(skipped) : "") + " in " +
           format_hms(seconds_since(t_start)));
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
    sub->add_option("--res", o->res, "Resolution WIDTHxHEIGHT (overrides render.width/height)");
    sub->add_option("-t,--threads,--nthreads", o->threads,
                    "Threads (0 = all; default SLURM_CPUS_PER_TASK if set)")
        ->check(CLI::Range(0, 4096));
    sub->add_option("--seed", o->seed, "Random seed (overrides render.seed)");
    sub->add_flag("--lock-seed", o->lock_seed,
                  "Same noise pattern on every frame (perception stimuli)");
    sub->add_option(
        "-o,--output", o->output,
        "Output pattern: out/a.####.exr, out/a.$F4.exr, out/a.%04d.exr; '//' = scene's directory");
    sub->add_option("-D,--define", o->defines,
                    "Override a scene value: -D render.spp=16 -D tree[0].seed=3")
        ->allow_extra_args(false);
    sub->add_flag("--skip-existing", o->skip_existing,
                  "Skip frames whose EXR exists with the same scene hash, spp and size");
    sub->add_option("--stats-json", o->stats_json, "Write run and per-frame statistics as JSON");
    sub->add_option("--cache", o->cache,
                    "Use a simulation cache (iamatree simulate -o) instead of simulating");
    sub->add_option("--progress", o->progress,
                    "auto (bar on a terminal, else lines), bar, lines, none")
        ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
    sub->add_option("--progress-interval", o->progress_interval_s,
                    "Seconds between progress lines (default 10)")
        ->check(CLI::Range(0.0, 3600.0));
    sub->add_option("--renderer", o->renderer,
                    "path (default: Embree path tracer) or raster (OpenGL, the paper's look)")
        ->check(CLI::IsMember({"path", "raster"}));
    sub->add_option("--gl-device", o->gl_device,
                    "Raster: llvmpipe (default, pinned, reproducible) or any GL device")
        ->check(CLI::IsMember({"llvmpipe", "any"}));
    sub->add_option("--gl-backend", o->gl_backend,
                    "Raster: egl (default, EGL surfaceless) or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}));
    sub->add_flag("--list-frames", o->list_frames,
                  "Print the frames that would be rendered and exit");
    sub->callback([o, &exit_code] { exit_code = run_render(*o); });
}

}  // namespace iamatree::app
