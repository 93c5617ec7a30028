// The animation's length before simulating (pipeline/frame_count.h).
#include "pipeline/frame_count.h"

#include <algorithm>
#include <cmath>

#include "motion/load_motion.h"
#include "motion/resample.h"
#include "pipeline/motion_options.h"

namespace iamatree::pipeline {

int output_frame_count(std::int64_t steps, double rate_hz, double fps) {
    return static_cast<int>(std::floor(static_cast<double>(steps) * fps / rate_hz + 1e-9)) + 1;
}

int predicted_frame_count(const scene::Scene& scene) {
    const double fps = scene.render.fps;
    if (!scene.trees.empty()) {
        std::int64_t steps = 0;
        for (const scene::TreeSpec& t : scene.trees) {
            const MotionOptions o = motion_options(t.options);
            const motion::Motion m = motion::load_motion(t.motion, o.load);
            // analyze_motion's table: the motion at the analysis rate; the simulation steps
            // through it (TreeSim::natural_steps = frames - 1).
            const int n = m.fps == o.analysis.rate_hz
                              ? m.frame_count
                              : motion::resampled_frame_count(m, o.analysis.rate_hz);
            steps = std::max<std::int64_t>(steps, std::max(n, 1) - 1);
        }
        return output_frame_count(
            steps, motion_options(scene.trees.front().options).analysis.rate_hz, fps);
    }
    int frames = 0;
    for (const scene::PerformerSpec& p : scene.performers) {
        const motion::Motion m = motion::load_motion(p.motion, motion_options(p.options).load);
        frames = std::max(frames, motion::resampled_frame_count(m, fps));  // as load() does
    }
    return frames;
}

}  // namespace iamatree::pipeline
