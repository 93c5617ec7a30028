// `iamatree clip PATTERN --frames RANGE -o clip.mp4|clip.mov`: rendered frames -> a video through
// Debian's ffmpeg (src/video/). Frames come from the PNG beside each EXR, or from the EXR through
// the same view transform when the PNG is absent. Options: docs/CLI.md "clip"; docs/FARM.md.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_choice.h"
#include "app/commands.h"
#include "app/progress.h"
#include "core/error.h"
#include "core/log.h"
#include "image/display_frame.h"
#include "image/view_transform.h"
#include "scene/frame_range.h"
#include "scene/output_pattern.h"
#include "scene/scene.h"
#include "video/clip_encoder.h"

namespace fs = std::filesystem;

namespace iamatree::app {
namespace {

// Which file of a frame feeds the clip.
enum class FrameSource { Auto, Png, Exr };
inline constexpr EnumName<FrameSource> kFrameSourceNames[] = {
    {FrameSource::Auto, "auto"}, {FrameSource::Png, "png"}, {FrameSource::Exr, "exr"}};
constexpr std::span<const EnumName<FrameSource>> enum_names(FrameSource) {
    return kFrameSourceNames;
}

struct ClipOptions {
    std::string pattern, frames, output, scene;
    video::Codec codec = video::Codec::H264;
    FrameSource from = FrameSource::Auto;
    std::optional<image::ViewKind> view;
    ProgressMode progress = ProgressMode::Auto;
    std::optional<double> fps, exposure_ev;
    int crf = 18;
    bool allow_gaps = false;
    double progress_interval_s = 10.0;
};

bool exists(const std::string& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

// The file a frame is taken from: the PNG (display pixels as the artist saw them) unless the
// codec keeps alpha, which only the EXR has; the other one when the preferred one is missing.
std::optional<std::string> frame_source(const ClipOptions& o, int frame, bool want_alpha) {
    const std::string main = scene::expand_output_pattern(o.pattern, frame);
    const bool main_is_exr = fs::path(main).extension() == ".exr";
    const std::string exr = main_is_exr ? main : scene::replace_extension(main, ".exr");
    const std::string png = main_is_exr ? scene::replace_extension(main, ".png") : main;
    if (o.from == FrameSource::Png) return exists(png) ? std::optional(png) : std::nullopt;
    if (o.from == FrameSource::Exr) return exists(exr) ? std::optional(exr) : std::nullopt;
    const std::string& first = want_alpha ? exr : png;
    const std::string& second = want_alpha ? png : exr;
    if (exists(first)) return first;
    if (exists(second)) return second;
    return std::nullopt;
}

// "Clip [#####     ]  50%  Frame 375/750  00:00:10 | ETA 00:00:10" on a terminal, else lines on
// stdout every interval (like render's, docs/CLI.md "Progress").
class ClipProgress {
public:
    ClipProgress(ProgressMode mode, long long total, double interval_s)
        : m_mode(mode), m_total(total), m_interval_s(interval_s) {}
    void update(long long done) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        if (m_mode == ProgressMode::None || m_total <= 0) return;
        const double f = std::min(1.0, static_cast<double>(done) / static_cast<double>(m_total));
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        const double eta = f > 0 ? t * (1 - f) / f : -1;
        if (f < 1.0 && t - m_last < (m_mode == ProgressMode::Bar ? 0.5 : m_interval_s)) return;
        m_last = t;
        if (m_mode == ProgressMode::Bar) {
            const int filled = static_cast<int>(f * 30);
            std::fprintf(stderr, "\rClip [%s%s] %3d%%  Frame %lld/%lld  %s | ETA %s ",
                         std::string(filled, '#').c_str(), std::string(30 - filled, ' ').c_str(),
                         static_cast<int>(f * 100), done, m_total, format_hms(t).c_str(),
                         format_hms(eta).c_str());
            if (f >= 1.0) std::fputc('\n', stderr);
            std::fflush(stderr);
        } else {
            std::printf("Clip Frame %lld/%lld | Elapsed:%s | Remaining:%s\n", done, m_total,
                        format_hms(t).c_str(), format_hms(eta).c_str());
            std::fflush(stdout);
        }
        if (f >= 1.0) m_mode = ProgressMode::None;
    }

private:
    std::mutex m_mutex;
    ProgressMode m_mode;
    long long m_total;
    double m_interval_s, m_last = -1e9;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

int run_clip(const ClipOptions& o) {
    // Everything that can be refused is refused before the first frame is read.
    const video::VideoTools tools = video::find_video_tools();
    const video::Codec codec = o.codec;
    const std::string ext = fs::path(o.output).extension().string();
    if (ext != ".mp4" && ext != ".mov")
        throw_input_error(SourceLoc{o.output},
                          "unknown clip extension '" + ext + "' (expected .mp4 for H.264 or .mov)");
    if (ext == ".mp4" && codec != video::Codec::H264)
        throw_input_error(SourceLoc{o.output},
                          "ProRes goes in a QuickTime file: use -o CLIP.mov with --codec " +
                              std::string(enum_name(codec)));
    if (o.crf < 0 || o.crf > 51) throw_input_error("", 0, "--crf must be 0 to 51 (default 18)");

    std::optional<scene::Scene> scene;
    if (!o.scene.empty()) scene = scene::load_scene(o.scene);
    image::ViewTransform view;
    if (scene) view = scene::view_transform(scene->render);
    if (o.view) {  // --view names a built-in curve, replacing an OCIO view of the scene
        view.kind = *o.view;
        view.ocio.reset();
    }
    if (o.exposure_ev) view.exposure_ev = *o.exposure_ev;

    const std::vector<int> frames = scene::parse_frame_range(o.frames, "--frames");
    const bool alpha = video::codec_has_alpha(codec);
    std::vector<std::string> sources;
    std::vector<int> missing;
    for (int f : frames) {
        if (auto s = frame_source(o, f, alpha))
            sources.push_back(*s);
        else
            missing.push_back(f);
    }
    if (!missing.empty() && !o.allow_gaps)
        throw_input_error(SourceLoc{o.pattern},
                          std::to_string(missing.size()) +
                              " frame(s) missing: " + scene::format_frame_range(missing) +
                              " (render them, or pass --allow-gaps to leave them out)");
    if (sources.empty()) throw_input_error(SourceLoc{o.pattern}, "no frames found");
    if (!missing.empty())
        warn("leaving out " + std::to_string(missing.size()) +
             " missing frame(s): " + scene::format_frame_range(missing));

    const image::DisplayFrame first = image::read_display_frame(sources[0], view, alpha);
    video::ClipSettings settings;
    settings.codec = codec;
    settings.crf = o.crf;
    settings.width = first.width;
    settings.height = first.height;
    settings.fps = o.fps ? *o.fps : first.fps > 0 ? first.fps : scene ? scene->render.fps : 25.0;

    ClipProgress progress(resolve_progress_mode(o.progress), static_cast<long long>(sources.size()),
                          o.progress_interval_s);
    char what[160];
    std::snprintf(what, sizeof what, "encoding %zu frame(s) %dx%d at %g fps as %s", sources.size(),
                  first.width, first.height, settings.fps, std::string(enum_name(codec)).c_str());
    inform(what);
    video::encode_clip(
        tools, settings, sources.size(),
        [&](std::size_t i) {
            image::DisplayFrame f =
                i == 0 ? first : image::read_display_frame(sources[i], view, alpha);
            if (f.width != first.width || f.height != first.height)
                throw_input_error(SourceLoc{sources[i]}, "frame is " + std::to_string(f.width) +
                                                             "x" + std::to_string(f.height) +
                                                             ", the first one " +
                                                             std::to_string(first.width) + "x" +
                                                             std::to_string(first.height));
            return f;
        },
        o.output, [&](long long n) { progress.update(n); });
    progress.update(static_cast<long long>(sources.size()));
    std::printf("Saved: '%s'\n", o.output.c_str());
    std::fflush(stdout);
    return 0;
}

}  // namespace

void add_clip_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<ClipOptions>();
    CLI::App* sub = app.add_subcommand(
        "clip", "Encode rendered frames as a video (H.264 .mp4, ProRes .mov) through ffmpeg");
    sub->add_option("pattern", o->pattern, "Frame pattern, e.g. out/a.####.exr or out/a.####.png")
        ->required();
    sub->add_option("-f,--frames", o->frames, "Frames: 0-749, 1-100x2, 1,5,10-20")->required();
    sub->add_option("-o,--output", o->output, "Clip file: .mp4 (H.264) or .mov")->required();
    sub->add_option("--fps", o->fps,
                    "Frame rate (default: the frames' FramesPerSecond, --scene's render.fps, 25)")
        ->check(CLI::Range(0.001, 1000.0));
    add_choice_option(*sub, "--codec", o->codec,
                      "h264 (yuv420p, BT.709), prores (422 HQ 10 bit), prores4444 (alpha)");
    sub->add_option("--crf", o->crf, "H.264 quality, 0 (lossless) to 51; default 18");
    sub->add_flag("--allow-gaps", o->allow_gaps, "Leave missing frames out instead of refusing");
    add_choice_option(*sub, "--from", o->from,
                      "auto (the PNG, else the EXR; the EXR first for prores4444), png, exr");
    sub->add_option("--scene", o->scene, "Scene the frames come from: its fps and view transform");
    add_choice_option(
        *sub, "--view", o->view,
        "View transform for EXR frames (default: --scene's render.view, aces-narkowicz)");
    sub->add_option("--exposure", o->exposure_ev, "Exposure in EV for EXR frames");
    add_progress_options(*sub, o->progress, o->progress_interval_s);
    sub->callback([o, &exit_code] { exit_code = run_clip(*o); });
}

}  // namespace iamatree::app
