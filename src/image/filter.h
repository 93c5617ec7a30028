#pragma once
// Pixel reconstruction filters. The renderer draws each pixel's samples uniformly over the
// filter's support [-radius, radius]² around the pixel centre and stores the weighted mean
// sum(w·L) / sum(w) in that pixel only (no splatting into neighbours, so tiles never race).
#include <string>

namespace iamatree::image {

enum class FilterKind { Box, Triangle, Gaussian, BlackmanHarris };

struct Filter {
    FilterKind kind = FilterKind::BlackmanHarris;
    float radius = 1.5f;  // support half-width [pixels]; box uses it too (0.5 = one pixel)

    // Separable weight w(dx)·w(dy) at offset (dx, dy) from the pixel centre; 0 outside.
    float evaluate(float dx, float dy) const { return evaluate_1d(dx) * evaluate_1d(dy); }
    float evaluate_1d(float x) const;
};

// "box" | "triangle" | "gaussian" | "blackman-harris"; throws an input error otherwise.
FilterKind filter_from_name(const std::string& name);
const char* filter_name(FilterKind kind);

}  // namespace iamatree::image
