#include "app/render_plan.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/figure_options.h"
#include "app/render_chunk.h"
#include "app/render_common.h"
#include "app/worker_threads.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/strings.h"
#include "pipeline/animation_framing.h"
#include "pipeline/frame_count.h"
#include "scene/frame_range.h"
#include "scene/output_pattern.h"

namespace fs = std::filesystem;

namespace iamatree::app {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

namespace {

// Transparent film and crop windows are the path tracer's (the raster renderer draws whole,
// opaque frames).
void check_renderer_supports(const scene::Scene& scene) {
    const scene::RenderSettings& r = scene.render;
    if (r.renderer != scene::RendererKind::Raster) return;
    if (r.film != scene::FilmMode::Opaque)
        throw_input_error(scene.file, 0,
                          "render.film = \"transparent\" needs the path renderer (the raster "
                          "renderer has no shadow catcher)");
    if (!r.crop.whole())
        throw_input_error(scene.file, 0, "render.crop / --crop needs the path renderer");
}

// A cache made from another scene (other trees, motions, mapping, fps or software) is refused,
// naming what differs.
void check_cache_matches(const pipeline::SceneAnimation& a, const scene::Scene& scene,
                         const std::string& cache) {
    if (a.trees().size() != scene.trees.size())
        throw_input_error(cache, 0,
                          "the cache has " + std::to_string(a.trees().size()) +
                              " tree(s), the scene " + std::to_string(scene.trees.size()) +
                              " (re-run 'iamatree simulate " + scene.file + "')");
    if (a.fps() != scene.render.fps)
        throw_input_error(cache, 0,
                          "the cache is at " + std::to_string(a.fps()) + " fps, the scene's " +
                              "render.fps is " + std::to_string(scene.render.fps) +
                              " (re-run 'iamatree simulate " + scene.file + "')");
    const std::string expected = versioned_hash(scene.animation_hash);
    if (a.animation_hash() != expected)
        throw_input_error(cache, 0,
                          "the cache was made from other inputs (animation hash " +
                              a.animation_hash() + ", the scene's is " + expected +
                              ": a tree, motion, calibration, mapping, palette or the software "
                              "changed); re-run 'iamatree simulate " +
                              scene.file + "'");
}

std::string fps_text(double fps) {
    std::ostringstream s;
    s << fps;
    return s.str();
}

// Every frame asked for is one of the animation's `frame_count` frames.
void check_frames_inside(const std::vector<int>& frames, int frame_count,
                         const scene::Scene& scene) {
    for (int f : frames)
        if (f < 0 || f >= frame_count)
            throw_input_error(scene.file, 0,
                              "frame " + std::to_string(f) + " of --frames/render.frames '" +
                                  scene.render.frames + "' is outside the animation (frames 0-" +
                                  std::to_string(frame_count - 1) + ": " +
                                  std::to_string(frame_count) + " frames at " +
                                  fps_text(scene.render.fps) + " fps)");
}

}  // namespace

bool check_output_extension(const std::string& pattern) {
    const std::string ext = lower(fs::path(pattern).extension().string());
    if (ext == ".exr") return false;
    if (ext == ".png" || ext == ".tif" || ext == ".tiff") return true;
    throw_input_error(pattern, 0,
                      "unsupported output format '" + ext +
                          "' (expected .exr, which writes a PNG beside it, or .png, .tif, .tiff)");
}

FrameOutputs RenderPlan::outputs(int frame) const {
    const std::string main = scene::expand_output_pattern(pattern, frame);
    if (display_only) return {"", main};
    return {main, scene::replace_extension(main, ".png")};
}

std::vector<std::string> option_defines(const RenderOptions& o) {
    std::vector<std::string> d = o.defines;
    if (!o.frames.empty()) d.push_back("render.frames=" + toml_quote(o.frames));
    if (o.spp) d.push_back("render.spp=" + std::to_string(*o.spp));
    if (o.min_spp) d.push_back("render.min_spp=" + std::to_string(*o.min_spp));
    if (o.noise_threshold) {  // %.17g: the double as given, always a TOML float
        char value[40];
        std::snprintf(value, sizeof value, "%.17g", *o.noise_threshold);
        std::string v = value;
        if (v.find_first_of(".eEn") == std::string::npos) v += ".0";
        d.push_back("render.noise_threshold=" + v);
    }
    if (o.threads) d.push_back("render.threads=" + std::to_string(*o.threads));
    if (o.seed) d.push_back("render.seed=" + std::to_string(*o.seed));
    if (o.lock_seed) d.push_back("render.lock_seed=true");
    if (o.shutter) d.push_back("camera.shutter=" + std::to_string(*o.shutter));
    auto quoted = [](auto e) { return toml_quote(std::string(enum_name(e))); };
    if (o.renderer) d.push_back("render.renderer=" + quoted(*o.renderer));
    if (o.gl_device) d.push_back("render.gl_device=" + quoted(*o.gl_device));
    if (o.gl_backend) d.push_back("render.gl_backend=" + quoted(*o.gl_backend));
    if (!o.output.empty()) d.push_back("output=" + toml_quote(o.output));
    if (o.film) d.push_back("render.film=" + quoted(*o.film));
    if (o.depth) d.push_back("render.bit_depth=" + std::to_string(*o.depth));
    if (o.dpi) d.push_back("render.dpi=" + toml_number(*o.dpi));
    if (!o.crop.empty()) d.push_back("render.crop=" + crop_define(o.crop));
    if (!o.size.empty()) {
        if (!o.res.empty())
            throw_input_error("", 0, "--size and --res both set the resolution: give one");
        if (!o.dpi)
            throw_input_error("", 0, "--size '" + o.size + "' needs --dpi (pixels = size × dpi)");
        const PixelSize px = parse_print_size(o.size, *o.dpi);
        d.push_back("render.width=" + std::to_string(px.width));
        d.push_back("render.height=" + std::to_string(px.height));
    }
    if (!o.camera.empty()) d.push_back("camera.shot=" + toml_quote(o.camera));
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

RenderPlan plan_render(const RenderOptions& o, bool simulate) {
    const auto t_start = std::chrono::steady_clock::now();
    RenderPlan plan;
    const std::string scene_path = o.scene.empty() ? default_scene_path() : o.scene;
    plan.scene = scene::load_scene(scene_path, option_defines(o));
    plan.scene.hash = versioned_hash(plan.scene.hash);
    const scene::Scene& scene = plan.scene;
    plan.load_s = seconds_since(t_start);
    // Checked before any long work: the output's format and folder, what the renderer can do,
    // the view transform (an OCIO config and view).
    plan.display_only = check_output_extension(scene.output);
    check_writable_directory(scene.output);
    check_renderer_supports(scene);
    plan.view = scene::view_transform(scene.render);

    // Frames: the scene's (or --frames) range; none given -> the middle of the performance.
    // A farm task renders its chunk of the list (app/render_chunk.h), known before simulating.
    if (o.chunk_size) plan.chunk_index = resolve_chunk_index(o.chunk_index);
    auto chunk_of = [&](const std::vector<int>& all) {
        return o.chunk_size ? select_chunk(all, *o.chunk_size, *plan.chunk_index) : all;
    };
    if (!scene.render.frames.empty())
        plan.frames = chunk_of(scene::parse_frame_range(scene.render.frames, "frames"));
    plan.pattern = scene.output;
    if (!simulate && !plan.frames.empty()) return plan;
    check_film_limit(scene, o.limits);
    if (o.cache.empty()) check_leaf_limit(scene, o.limits);
    // Frames past the end fail now, from the motions' lengths, not after the simulation.
    if (o.cache.empty() && !plan.frames.empty() &&
        (!scene.trees.empty() || !scene.performers.empty()))
        check_frames_inside(plan.frames, pipeline::predicted_frame_count(scene), scene);

    // Simulate once (or read a cache) — every frame of a chunk comes from the same animation,
    // so frames do not depend on where a farm splits the range.
    const auto t_sim = std::chrono::steady_clock::now();
    // Motion blur needs the trees inside each frame's shutter: a cache holds them for the
    // shutter `simulate` was run with. Another shutter re-simulates (the same frames, with the
    // states this render needs) rather than drawing wrong trails.
    bool resimulate = false;
    // Performers first: framing over the animation frames them with the trees while simulating.
    if (!scene.performers.empty())
        plan.performers = pipeline::PerformerAnimation::load(scene.performers, scene.render.fps);
    std::optional<pipeline::AnimationFraming> framing;  // filled while simulating
    if (!o.cache.empty()) {
        check_cache_file_limit(o.cache, o.limits);
        plan.animation = pipeline::SceneAnimation::read_cache(o.cache);
        check_cache_matches(*plan.animation, scene, o.cache);
        const double shutter = animation_shutter(scene);
        if (plan.animation->shutter() != shutter && !scene.trees.empty()) {
            char text[96];
            std::snprintf(text, sizeof text, "camera.shutter = %g, this render %g",
                          plan.animation->shutter(), shutter);
            warn("--cache " + o.cache + ": its motion-blur states are for " + text +
                 "; re-simulating the trees (simulate with this render's camera.shutter to "
                 "use the cache)");
            check_leaf_limit(scene, o.limits);
            resimulate = true;
        }
    }
    if ((o.cache.empty() || resimulate) && !scene.trees.empty()) {
        inform("simulating " + std::to_string(scene.trees.size()) + " tree(s) of " + scene.file);
        pipeline::AnimationOptions options =
            checked_animation_options(scene, scene.render.fps, o.limits);
        // Known frames: simulate up to the last one only, and free the other frames' records as
        // the simulation passes them (time and memory follow the frames rendered).
        // Framing over the animation reads every frame's bounds: it simulates them all and
        // reads each one as it is made.
        const bool frames_whole_animation = pipeline::frames_over_animation(scene);
        if (!plan.frames.empty() && !o.whole_animation) {
            const auto [first, last] = std::minmax_element(plan.frames.begin(), plan.frames.end());
            if (!frames_whole_animation) options.last_frame = *last;
            options.first_read_frame = *first;
            options.last_read_frame = *last;
        }
        if (frames_whole_animation) {
            framing.emplace(scene);
            options.each_frame = [&framing, &plan](int f, scene::FrameGeometry& g) {
                if (plan.performers) plan.performers->add_to(g, f);
                framing->add(g);
            };
        }
        plan.animation = pipeline::SceneAnimation::simulate(scene.trees, options);
        // Performers longer than the trees: their last frames (as SceneCamera walks them).
        for (int f = plan.animation->frame_count();
             framing && plan.performers && f < plan.performers->frame_count(); ++f) {
            scene::FrameGeometry g;
            plan.performers->add_to(g, f);
            framing->add(g);
        }
    }
    plan.simulate_s = seconds_since(t_sim);
    // The trees set the length; a scene with performers only, the longest performer.
    const int frame_count = plan.animation    ? plan.animation->frame_count()
                            : plan.performers ? plan.performers->frame_count()
                                              : 0;
    if (plan.frames.empty()) plan.frames = chunk_of({frame_count > 0 ? frame_count / 2 : 0});
    if (plan.animation || plan.performers) check_frames_inside(plan.frames, frame_count, scene);
    if (framing)
        plan.camera.emplace(scene, *framing);
    else
        plan.camera.emplace(scene, plan.animation ? &*plan.animation : nullptr,
                            plan.performers ? &*plan.performers : nullptr);
    if (plan.frames.size() > 1 && !scene::has_frame_token(plan.pattern))
        plan.pattern = scene::with_frame_token(plan.pattern);
    return plan;
}

}  // namespace iamatree::app
