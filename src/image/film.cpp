#include "image/film.h"

#include <limits>

#include "core/error.h"

namespace iamatree::image {

void Film::reset(int w, int h) {
    if (w <= 0 || h <= 0 || static_cast<long long>(w) * h > (1LL << 28))
        throw_input_error(SourceLoc{}, "film resolution " + std::to_string(w) + "x" +
                                           std::to_string(h) +
                                           " out of range (expected 1..16384 each)");
    width = w;
    height = h;
    const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    beauty.assign(n, Vec4f(0.0f));
    albedo.assign(n, Vec3f(0.0f));
    normal.assign(n, Vec3f(0.0f));
    depth.assign(n, std::numeric_limits<float>::infinity());
    sample_count.assign(n, 0.0f);
    origin_x = origin_y = 0;
    full_width = w;
    full_height = h;
}

void Film::set_window(int x0, int y0, int full_w, int full_h) {
    if (x0 < 0 || y0 < 0 || x0 + width > full_w || y0 + height > full_h)
        throw_internal_error("film window outside the full image");
    origin_x = x0;
    origin_y = y0;
    full_width = full_w;
    full_height = full_h;
}

}  // namespace iamatree::image
