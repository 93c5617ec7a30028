// What render settings mean beyond their values (scene.h): a crop window's pixel bounds (pbrt's
// rule) and the view transform render.view names.
#include <algorithm>
#include <cmath>

#include "image/ocio_view.h"
#include "scene/scene.h"

namespace iamatree::scene {

PixelWindow crop_pixels(const CropWindow& crop, int width, int height) {
    auto edge = [](double fraction, int size) {
        return std::clamp(static_cast<int>(std::ceil(fraction * size)), 0, size);
    };
    PixelWindow w{edge(crop.x0, width), edge(crop.x1, width), edge(crop.y0, height),
                  edge(crop.y1, height)};
    // A window thinner than a pixel still renders the pixel it touches.
    if (w.x1 <= w.x0) w.x1 = std::min(width, w.x0 + 1), w.x0 = w.x1 - 1;
    if (w.y1 <= w.y0) w.y1 = std::min(height, w.y0 + 1), w.y0 = w.y1 - 1;
    return w;
}

image::ViewTransform view_transform(const RenderSettings& r) {
    if (!r.ocio_view.empty())
        return image::make_ocio_view_transform(r.ocio_view, r.ocio_config, r.exposure_ev);
    image::ViewTransform v;
    v.kind = r.view;
    v.exposure_ev = r.exposure_ev;
    return v;
}

}  // namespace iamatree::scene
