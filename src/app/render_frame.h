#pragma once
// `iamatree render`, step 2 of 3: one frame — its geometry from the animation, the path
// tracer, the EXR and the PNG (each written atomically) and the frame's stats line.
#include <cstddef>
#include <string>

#include "app/frame_renderer.h"
#include "app/progress.h"
#include "app/render_plan.h"
#include "image/film.h"
#include "image/view_transform.h"

namespace iamatree::app {

// What every frame of a run shares.
struct FrameContext {
    const RenderPlan& plan;
    FrameRenderer& renderer;
    image::ViewTransform view;
    ProgressMode progress = ProgressMode::Lines;
    double progress_interval_s = 10.0;
    std::string software, command_line;
};

struct FrameResult {
    int frame = 0;
    FrameOutputs outputs;
    std::size_t leaves = 0;
    FrameRenderer::Frame render;
    double write_s = 0.0, frame_s = 0.0;
};

// Renders and writes `frame`; prints "Saved: …" lines and the "Fra:…" stats line on stdout.
FrameResult render_frame(const FrameContext& context, int frame, image::Film& film);

// --skip-existing: every file of the frame is whole and carries this scene's content hash (which
// covers the renderer, samples, size, every input file and the software version).
bool frame_is_current(const RenderPlan& plan, const FrameOutputs& outputs);

}  // namespace iamatree::app
