#include "scene/camera_keys.h"

#include <algorithm>

#include "scene/hermite.h"

namespace iamatree::scene {
namespace {

// The animated values of one key as two vectors, so one Hermite evaluation serves them all.
struct KeyValues {
    Vec3 position, look_at, lens;  // lens = (fov_deg, focus_distance, aperture_radius)
};
KeyValues values_of(const CameraKey& k) {
    return {k.position, k.look_at, Vec3(k.fov_deg, k.focus_distance, k.aperture_radius)};
}

// Catmull-Rom's tangent at key i on the key times as knots (d/dt, per second); zero at the ends.
Vec3 tangent(const std::vector<CameraKey>& k, std::size_t i, Vec3 (*field)(const KeyValues&)) {
    if (i == 0 || i + 1 >= k.size()) return Vec3(0.0);
    const double h0 = k[i].time_s - k[i - 1].time_s, h1 = k[i + 1].time_s - k[i].time_s;
    const Vec3 d0 = (field(values_of(k[i])) - field(values_of(k[i - 1]))) / h0;
    const Vec3 d1 = (field(values_of(k[i + 1])) - field(values_of(k[i]))) / h1;
    return (d0 * h1 + d1 * h0) / (h0 + h1);
}

Vec3 segment_point(const std::vector<CameraKey>& k, std::size_t i, double s,
                   Vec3 (*field)(const KeyValues&)) {
    const double h = k[i + 1].time_s - k[i].time_s;
    return hermite_point(field(values_of(k[i])), tangent(k, i, field) * h,
                         field(values_of(k[i + 1])), tangent(k, i + 1, field) * h, s);
}

}  // namespace

Camera camera_at_time(const Camera& base, const CameraKeys& keys, double t_s) {
    const std::vector<CameraKey>& k = keys.keys;
    if (k.empty()) return base;
    KeyValues v;
    if (t_s <= k.front().time_s) {
        v = values_of(k.front());
    } else if (t_s >= k.back().time_s) {
        v = values_of(k.back());
    } else {
        const std::size_t i =
            static_cast<std::size_t>(
                std::upper_bound(k.begin(), k.end(), t_s,
                                 [](double t, const CameraKey& key) { return t < key.time_s; }) -
                k.begin()) -
            1;
        const double s = (t_s - k[i].time_s) / (k[i + 1].time_s - k[i].time_s);
        v.position = segment_point(k, i, s, [](const KeyValues& x) { return x.position; });
        v.look_at = segment_point(k, i, s, [](const KeyValues& x) { return x.look_at; });
        v.lens = segment_point(k, i, s, [](const KeyValues& x) { return x.lens; });
    }
    Camera c = base;
    c.position = v.position;
    c.look_at = v.look_at;
    // A Catmull-Rom tangent may overshoot between keys: keep the lens in its domain.
    if (keys.fov) c.fov_deg = std::clamp(v.lens.x, 1.0, 170.0);
    if (keys.focus) c.focus_distance = std::max(v.lens.y, 0.0);
    if (keys.aperture) c.aperture_radius = std::max(v.lens.z, 0.0);
    return c;
}

}  // namespace iamatree::scene
