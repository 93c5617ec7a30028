#include "render/path/shadow_catcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "render/path/sampler.h"

namespace iamatree::render {
namespace {
constexpr float kPi = 3.14159265358979f;

float luminance(const Vec3f& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// Cosine-weighted direction about +Z (the ground's normal): pdf = cosθ/π.
Vec3f cosine_up(Vec2f u) {
    const float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x))};
}

// Irradiance on the ground of one sun sample (cosθ·L/pdf; 0 below the horizon), for the mean.
float sun_irradiance(const LightSample& ls) {
    return ls.pdf > 0.0f && ls.wi.z > 0.0f ? luminance(ls.radiance) * ls.wi.z / ls.pdf : 0.0f;
}
}  // namespace

ShadowCatcher::ShadowCatcher(const FrameScene& scene, const Sun& sun, const Sky& sky)
    : m_scene(scene), m_sun(sun), m_sky(sky) {
    // Both unoccluded integrals on a fixed grid of cell centres (deterministic). In the cosine
    // warp a cell of the unit square is a patch of the hemisphere with equal cosθ·dω, so the
    // sky's irradiance is π × the mean luminance of the cells, and the cells are its table.
    constexpr int kGrid = 32;
    double sun_sum = 0.0, sky_sum = 0.0;
    std::vector<float> cells(static_cast<std::size_t>(kGrid * kGrid));
    for (int v = 0; v < kGrid; ++v)
        for (int u = 0; u < kGrid; ++u) {
            const Vec2f c((static_cast<float>(u) + 0.5f) / kGrid,
                          (static_cast<float>(v) + 0.5f) / kGrid);
            if (m_sun.enabled()) sun_sum += sun_irradiance(m_sun.sample(c));
            const float l = luminance(m_sky.radiance(cosine_up(c)));
            cells[static_cast<std::size_t>(v * kGrid + u)] = l;
            sky_sum += kPi * l;
        }
    m_sun_e = static_cast<float>(sun_sum / (kGrid * kGrid));
    m_sky_e = static_cast<float>(sky_sum / (kGrid * kGrid));
    if (m_sky_e > 0.0f) m_sky_directions = Distribution2D(cells, kGrid, kGrid);
}

float ShadowCatcher::alpha(const CameraRay& ray, const Hit& hit, bool found, Sampler& sampler,
                           std::uint32_t& rays) const {
    const float total = unoccluded_irradiance();
    if (!found || !(total > 0.0f) || ray.direction.z >= 0.0f) return 0.0f;  // sky, or from below
    const Vec3f p = ray.origin + ray.direction * hit.t;
    const Vec3f org =
        p + Vec3f(0.0f, 0.0f, 1e-4f * (1.0f + std::max(std::fabs(p.x), std::fabs(p.y))));
    constexpr float kInf = std::numeric_limits<float>::infinity();
    float visible = 0.0f;
    if (m_sun_e > 0.0f) {
        sampler.set_dimension(kCameraDims);
        const LightSample ls = m_sun.sample(sampler.next2());
        ++rays;
        if (!m_scene.occluded(org, ls.wi, kInf)) visible += m_sun_e;
    }
    if (m_sky_e > 0.0f) {
        sampler.set_dimension(kCameraDims + 2);
        float pdf = 0.0f;
        const Vec3f w = cosine_up(m_sky_directions.sample(sampler.next2(), pdf));
        ++rays;
        if (!m_scene.occluded(org, w, kInf)) visible += m_sky_e;
    }
    return 1.0f - visible / total;
}

}  // namespace iamatree::render
