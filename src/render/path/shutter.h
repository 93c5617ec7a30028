#pragma once
// Motion blur: where in the shutter interval a camera sample looks. The sampler gives each
// sample a uniform value of its own (Sampler::time, a dimension no path vertex uses); the
// shutter curve's inverse CDF turns it into the instant in [0, 1] (0 = shutter open, 1 = close)
// that Embree interpolates the moving geometry at (RTCRay::time). docs/RENDERING.md.
#include <cmath>

#include "scene/scene.h"

namespace iamatree::render {

// box: uniform (every instant of the interval weighs the same). triangle: density 4 min(t, 1-t),
// CDF 2t² below the middle, so t = sqrt(u / 2) there (and the mirror image above).
inline float shutter_instant(scene::ShutterCurve curve, float u) {
    switch (curve) {
        case scene::ShutterCurve::Triangle:
            return u < 0.5f ? std::sqrt(0.5f * u) : 1.0f - std::sqrt(0.5f * (1.0f - u));
        case scene::ShutterCurve::Box:
            break;
    }
    return u;
}

}  // namespace iamatree::render
