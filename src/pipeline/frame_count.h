#pragma once
// How many output frames a scene's animation will have, known before simulating: from the motions'
// lengths alone (loaded with their load options, not analysed), by the rule SceneAnimation and
// PerformerAnimation follow. So `render --frames` past the end fails at once, not after the
// simulation.
#include <cstdint>

#include "scene/scene.h"

namespace iamatree::pipeline {

// Output frames of an animation `steps` simulation steps at `rate_hz` long, sampled at `fps`:
// floor(steps * fps / rate) + 1 (SceneAnimation::simulate uses it too).
int output_frame_count(std::int64_t steps, double rate_hz, double fps);

// The frame count of the scene's animation at render.fps: the trees' (the longest motion at the
// analysis rate), else the longest performer's, else 0.
int predicted_frame_count(const scene::Scene& scene);

}  // namespace iamatree::pipeline
