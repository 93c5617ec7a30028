#pragma once
// 8-bit display pixels of a rendered frame, for PNGs and video clips: one quantisation, so a clip
// made from the EXRs has exactly the pixels of the PNGs render writes beside them.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "image/view_transform.h"

namespace iamatree::image {

// Scene-linear RGB -> view transform -> round(255 v). `linear` holds `count` pixels `stride`
// floats apart (R,G,B first); `out` receives 3 bytes per pixel.
void encode_display_rgb8(const float* linear, std::size_t count, int stride,
                         const ViewTransform& view, std::uint8_t* out);

struct DisplayFrame {
    int width = 0, height = 0, channels = 0;  // 3 (RGB) or 4 (RGBA)
    std::vector<std::uint8_t> pixels;         // row 0 at the top, interleaved
    double fps = 0.0;  // the file's FramesPerSecond attribute (OpenEXR standard), 0 if absent
};

// A frame file as display bytes: an 8-bit PNG (or other display-referred image) is taken as is;
// an EXR goes through `view` (A = coverage when `alpha`). With `alpha`, a file without an alpha
// channel gets an opaque one. Throws an input error naming the file if it is unreadable.
DisplayFrame read_display_frame(const std::string& path, const ViewTransform& view, bool alpha);

}  // namespace iamatree::image
