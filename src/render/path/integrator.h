#pragma once
// Unidirectional path tracing with next-event estimation to the sun and the sky, combined with
// BSDF sampling by multiple importance sampling (power heuristic, β = 2), Russian roulette
// from the third vertex on. Every light path is counted exactly once (docs/RENDERING.md).
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "render/path/bsdf.h"
#include "render/path/camera.h"
#include "render/path/frame_scene.h"
#include "render/path/renderer.h"

namespace iamatree::render {

class Sampler;
class Sun;
class Sky;

struct PathResult {
    Vec3f radiance{0.0f};
    bool hit = false;  // the camera ray hit geometry (coverage / alpha)
    float catcher_alpha =
        0.0f;  // transparent film, no hit: the shadow catcher's (shadow_catcher.h)
    Vec3f albedo{0.0f}, normal{0.0f};
    float depth = 0.0f;  // along the view axis; only when hit
    std::uint32_t rays = 0;
};

struct IntegratorSettings {
    int max_depth = 8;  // surface vertices after the camera
    LightSampling light_sampling = LightSampling::Mis;
    float indirect_clamp = 0.0f;  // 0 = off
    // With Mis: does the sky get a NEE shadow ray at each vertex (else BSDF-sampled rays alone
    // find it, at full weight)? NeeOnly always samples it, BsdfOnly never.
    bool sky_nee = true;
};

class Integrator {
public:
    Integrator(const FrameScene& scene, const Sun& sun, const Sky& sky,
               const std::vector<MaterialParams>& materials, const IntegratorSettings& settings)
        : m_scene(scene), m_sun(sun), m_sky(sky), m_materials(materials), m_settings(settings) {
        m_lobes.reserve(materials.size());
        for (const MaterialParams& m : materials) m_lobes.emplace_back(m);
    }

    // The path of a camera ray the caller has already intersected (first_hit/first_found, from
    // FrameScene::intersect_packet). Allocates nothing, takes no locks.
    PathResult trace(const CameraRay& ray, const Hit& first_hit, bool first_found, Sampler& sampler,
                     const Vec3f& view_axis) const {
        return trace(ray.origin, ray.direction, ray.time, first_hit, first_found, sampler,
                     view_axis);
    }
    // The same, the camera ray as the pixel loop's packet arrays hold it.
    PathResult trace(const Vec3f& origin, const Vec3f& direction, float time, const Hit& first_hit,
                     bool first_found, Sampler& sampler, const Vec3f& view_axis) const;

    const FrameScene& scene() const { return m_scene; }

private:
    const FrameScene& m_scene;
    const Sun& m_sun;
    const Sky& m_sky;
    const std::vector<MaterialParams>& m_materials;
    IntegratorSettings m_settings;
    std::vector<Bsdf> m_lobes;  // per material, no frame yet (Bsdf::set_frame at each vertex)
};

}  // namespace iamatree::render
