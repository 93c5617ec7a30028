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
#include "app/progress.h"
#include "app/render_chunk.h"
#include "app/render_common.h"
#include "app/version.h"
#include "app/worker_threads.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "image/exr_writer.h"
#include "image/png_writer.h"
#include "image/view_transform.h"
#include "pipeline/scene_animation.h"
#include "render/path/renderer.h"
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
    std::optional<int> spp, threads, chunk_size, chunk_index;
    std::optional<std::uint64_t> seed;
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
    // On a Slurm allocation or in a container, default to the CPUs granted rather than every
    // core of the node (app/worker_threads.h).
    if (!o.threads) {
        if (const WorkerThreads w = default_worker_threads(); w.source != "cores")
            d.push_back("render.threads=" + std::to_string(w.count));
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
    const bool same = spec.get_string_attribute("sceneHash") == scene.hash &&
                      spec.get_int_attribute("samplesPerPixel", -1) == scene.render.spp &&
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
    // A farm task renders its chunk of the list (app/render_chunk.h), known before simulating.
    std::optional<int> chunk_index;
    if (o.chunk_size) chunk_index = resolve_chunk_index(o.chunk_index);
    auto chunk_of = [&](const std::vector<int>& all) {
        return o.chunk_size ? select_chunk(all, *o.chunk_size, *chunk_index) : all;
    };
    if (!scene.render.frames.empty())
        frames = chunk_of(scene::parse_frame_range(scene.render.frames, "frames"));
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
    if (frames.empty()) frames = chunk_of({frame_count > 0 ? frame_count / 2 : 0});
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

    render::PathRenderer renderer(scene);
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
        {"embree_config", renderer.embree_config()},
        {"frames_requested", scene::format_frame_range(frames)},
        {"chunk", chunk_index ? nlohmann::json{{"index", *chunk_index}, {"size", *o.chunk_size}}
                              : nlohmann::json()},
        {"time_s", {{"load", load_s}, {"simulate", simulate_s}}},
        {"frames", nlohmann::json::array()},
    };
    const std::string stats_path = expand_slurm_tokens(o.stats_json, chunk_index);
    auto save_stats = [&] {
        if (stats_path.empty()) return;
        stats["peak_rss_mb"] = peak_rss_mb();
        stats["time_s"]["total"] = seconds_since(t_start);
        write_file_atomically(stats_path, stats.dump(2) + "\n");
    };

    image::Film film;
    int rendered = 0, skipped = 0;
    for (int f : frames) {
        const auto [exr, png] = outputs(f);
        // The PNG too: a signal between the EXR's and the PNG's rename leaves only the EXR.
        // (Stopgap until --skip-existing validates every file of a frame, issue #13.)
        if (o.skip_existing && !exr.empty() && valid_existing(exr, scene) &&
            fs::is_regular_file(png)) {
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
        const render::RenderStats rs = renderer.render(
            geometry, f, film, [&progress](double fraction) { progress.update(fraction); });
        progress.update(1.0);
        progress.finish();

        const auto t_write = std::chrono::steady_clock::now();
        if (!exr.empty()) {
            image::ExrMetadata meta = renderer.metadata(f, rs);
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
        std::printf(
            "Fra:%d | Time:%s (%.2f s) | %.2f Mrays/s | BVH build %.1f ms%s | %zu leaves%s\n", f,
            format_hms(frame_s).c_str(), frame_s, rs.mrays_per_s, rs.bvh_build_ms,
            rs.static_rebuilt ? " (static rebuilt)" : "", geometry.leaves.size(),
            rs.nonfinite_samples
                ? (" | " + std::to_string(rs.nonfinite_samples) + " non-finite samples rejected")
                      .c_str()
                : "");
        std::fflush(stdout);
        stats["frames"].push_back({{"frame", f},
                                   {"exr", exr},
                                   {"png", png},
                                   {"leaves", geometry.leaves.size()},
                                   {"render_s", rs.render_s},
                                   {"bvh_build_ms", rs.bvh_build_ms},
                                   {"static_rebuilt", rs.static_rebuilt},
                                   {"rays", rs.rays},
                                   {"mrays_per_s", rs.mrays_per_s},
                                   {"nonfinite_samples", rs.nonfinite_samples},
                                   {"write_s", write_s},
                                   {"frame_s", frame_s}});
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
                    "Threads (0 = all; default: SLURM_CPUS_PER_TASK, else the cgroup quota / "
                    "affinity mask, else all cores)")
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
    sub->add_option("--stats-json", o->stats_json,
                    "Write run and per-frame statistics as JSON; %A %a %j = Slurm array job id, "
                    "task id, job id");
    sub->add_option("--chunk-size", o->chunk_size,
                    "Render only one chunk of N consecutive frames of the list (farm tasks)")
        ->check(CLI::Range(1, 1000000));
    sub->add_option("--chunk-index", o->chunk_index,
                    "Which chunk, from 0 (default SLURM_ARRAY_TASK_ID)")
        ->check(CLI::Range(0, 100000000));
    sub->add_option("--cache", o->cache,
                    "Use a simulation cache (iamatree simulate -o) instead of simulating");
    add_progress_options(*sub, o->progress, o->progress_interval_s);
    sub->add_flag("--list-frames", o->list_frames,
                  "Print the frames that would be rendered and exit");
    sub->callback([o, &exit_code] { exit_code = run_render(*o); });
}

}  // namespace iamatree::app
