#pragma once
// The resolved image of one frame: beauty and AOVs per pixel, row 0 at the top.
// The renderer writes each pixel exactly once (per-pixel accumulation inside its tile), so the
// film needs no locks and its contents do not depend on the thread count.
#include <cstddef>
#include <vector>

#include "core/math.h"

namespace iamatree::image {

struct Film {
    int width = 0, height = 0;
    std::vector<Vec4f> beauty;  // R,G,B scene-linear Rec.709; A = primary-ray coverage
    std::vector<Vec3f> albedo;  // first-hit reflectance (0 where the camera sees the sky)
    std::vector<Vec3f> normal;  // first-hit world-space unit normal facing the camera (0 on sky)
    std::vector<float> depth;   // camera-space distance along the view axis; +inf on sky
    std::vector<float> sample_count;  // samples accepted into the pixel (non-finite ones rejected)
    // Where the film sits in the full image (a crop window renders part of it, render.crop):
    // film pixel (x, y) is pixel (x + origin_x, y + origin_y) of a full_width × full_height
    // image. reset() makes the film the whole image.
    int origin_x = 0, origin_y = 0, full_width = 0, full_height = 0;

    Film() = default;
    Film(int w, int h) { reset(w, h); }
    // Resizes and clears every channel.
    void reset(int w, int h);
    // Places the film inside a larger image (crop window); throws if it does not fit.
    void set_window(int x0, int y0, int full_w, int full_h);
    bool cropped() const { return width != full_width || height != full_height; }
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x);
    }
    std::size_t pixel_count() const { return beauty.size(); }
};

}  // namespace iamatree::image
