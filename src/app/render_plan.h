#pragma once
// `iamatree render`, step 1 of 3: turning the command line into a plan — the scene with the
// options applied as overrides, the frames, the output names and the animation (simulated
// once, or read from a cache). Steps 2 and 3: render_frame.h (one frame), render_stats.h (the
// run's statistics).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cost_limits.h"
#include "app/progress.h"
#include "image/view_transform.h"
#include "pipeline/performer_animation.h"
#include "pipeline/scene_animation.h"
#include "pipeline/scene_camera.h"
#include "scene/scene.h"

namespace iamatree::app {

struct RenderOptions {
    std::string scene;
    std::string frames, res, output, stats_json, cache;
    // Simulate the whole animation even when the frames are known (a caller that reads other
    // frames than it renders: `figure`'s measures); else the simulation stops at the last frame.
    bool whole_animation = false;
    // Figure output (docs/CLI.md): --size W[unit]xH[unit] (needs --dpi), --crop x0,x1,y0,y1.
    std::string size, crop;
    std::optional<int> depth;
    std::optional<double> dpi;
    std::optional<scene::FilmMode> film;
    std::string camera;  // --camera: a [camera.shots.NAME] (camera.shot)
    ProgressMode progress = ProgressMode::Auto;
    std::optional<int> spp, min_spp, threads, chunk_size, chunk_index;
    std::optional<double> noise_threshold;
    std::optional<std::uint64_t> seed;
    std::optional<double> shutter;                // none = the scene's camera.shutter
    std::optional<scene::RendererKind> renderer;  // none = the scene's render.* value
    std::optional<scene::GlDevice> gl_device;
    std::optional<scene::GlBackend> gl_backend;
    bool lock_seed = false, skip_existing = false, list_frames = false;
    bool claim = false;  // --claim: split the range with other workers (app/frame_claim.h)
    double claim_stale_after_s = 86400.0;  // = kDefaultClaimStaleAfterS (frame_claim.h)
    double progress_interval_s = 10.0;
    std::vector<std::string> defines;
    CostLimits limits;  // checked before simulating (app/cost_limits.h)
};

// The files one frame writes: the EXR ("" for a PNG or TIFF pattern) and the display image
// (`png`: the PNG beside the EXR, or the pattern's own .png/.tif/.tiff).
struct FrameOutputs {
    std::string exr, png;
};

// The pattern's extension is one render writes (.exr, .png, .tif, .tiff); else an input error
// listing them. Returns true when the pattern names a display image only (no EXR).
bool check_output_extension(const std::string& pattern);

struct RenderPlan {
    scene::Scene scene;
    std::vector<int> frames;
    std::string pattern;  // output pattern (a frame token added when there are several frames)
    bool display_only = false;  // the pattern is a .png/.tif/.tiff: no EXR
    image::ViewTransform view;  // render.view resolved (an OCIO config loaded) before simulating
    std::optional<pipeline::SceneAnimation> animation;  // none: a scene without trees
    // none: a scene without [[performer]]; read from the motions even with --cache.
    std::optional<pipeline::PerformerAnimation> performers;
    std::optional<pipeline::SceneCamera> camera;  // each frame's camera (keys, framing)
    double load_s = 0.0, simulate_s = 0.0;
    std::optional<int> chunk_index;  // --chunk-size: which chunk of the frame list this task has

    FrameOutputs outputs(int frame) const;
};

// The overrides the options stand for, after the user's own -D (so options win).
std::vector<std::string> option_defines(const RenderOptions& o);

// Loads the scene and works out the frames. With `simulate` false (--list-frames) the
// animation is only built when the frame list depends on its length.
RenderPlan plan_render(const RenderOptions& o, bool simulate = true);

}  // namespace iamatree::app
