#pragma once
// Pixel reconstruction filters. The renderer draws each pixel's sample offsets from the pixel
// centre with density ∝ the filter over its support [-radius, radius]² (filter importance
// sampling), so the pixel is the plain mean of its samples, stored in that pixel only (no
// splatting into neighbours, so tiles never race). All filters here are non-negative.
#include <span>

#include "core/enum_names.h"

namespace iamatree::image {

enum class FilterKind { Box, Triangle, Gaussian, BlackmanHarris };
inline constexpr EnumName<FilterKind> kFilterKindNames[] = {
    {FilterKind::Box, "box"},
    {FilterKind::Triangle, "triangle"},
    {FilterKind::Gaussian, "gaussian"},
    {FilterKind::BlackmanHarris, "blackman-harris"}};
constexpr std::span<const EnumName<FilterKind>> enum_names(FilterKind) { return kFilterKindNames; }

struct Filter {
    FilterKind kind = FilterKind::BlackmanHarris;
    float radius = 1.5f;  // support half-width [pixels]; box uses it too (0.5 = one pixel)

    // Separable weight w(dx)·w(dy) at offset (dx, dy) from the pixel centre; 0 outside.
    float evaluate(float dx, float dy) const { return evaluate_1d(dx) * evaluate_1d(dy); }
    float evaluate_1d(float x) const;
};

}  // namespace iamatree::image
