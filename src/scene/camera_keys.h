#pragma once
// [[camera.key]] interpolation (docs/SCENES.md "Camera moves, framing and shots").
#include "scene/camera_move.h"
#include "scene/scene.h"

namespace iamatree::scene {

// The camera at time `t_s`: `base` with the keys' fields, interpolated by a cubic Hermite per
// segment whose tangents are Catmull-Rom's on the key times as knots (the derivative of the
// parabola through a key and its two neighbours: (h1·d0 + h0·d1) / (h0 + h1), h = segment
// durations, d = segment slopes), and zero at the first and last key. So the path passes through
// every key at its time, is C1 (velocity continuous) everywhere, eases in and out of the ends and
// holds the first key before it and the last key after it. No keys: `base` unchanged.
Camera camera_at_time(const Camera& base, const CameraKeys& keys, double t_s);

}  // namespace iamatree::scene
