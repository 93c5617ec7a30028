#pragma once
// The transparent film's primary-hit hook (render.film = "transparent", docs/RENDERING.md): a
// camera sample that sees the sky or the ground is not path traced. The sky is empty (alpha 0);
// the ground is a shadow catcher as in Cycles: black, with
//     alpha = 1 - E_visible / E_unoccluded,
// where E is the sun + sky irradiance reaching that ground point (luminance), E_visible what the
// scene's objects (trees, performers) let through. Per sample, E_visible is estimated with one
// sun-disc shadow ray (soft penumbrae) and one cosine-weighted sky shadow ray, using vertex 0's
// NEE sampler dimensions; E_unoccluded is the same integral without occluders, which for an
// infinite distant sky over a flat ground is one number per frame, tabulated at construction.
// The sky ray is drawn in proportion to the sky's L·cosθ (a 32×32 table over the hemisphere) and
// the sun ray uniformly over the disc, so each ray's unoccluded share is a constant (E_sky,
// E_sun): an open ground gets alpha exactly 0 with no noise, and the noise of a shadow is only
// that of its visibility.
// Composited over a background (premultiplied colour, "over"), the ground keeps its shadows and
// its sky occlusion and nothing else. Objects hit by camera rays are traced as in an opaque film;
// they still see the sky and the ground in their reflections and shadows.
#include <cstdint>

#include "render/path/camera.h"
#include "render/path/frame_scene.h"
#include "render/path/lights.h"

namespace iamatree::render {

class Sampler;

class ShadowCatcher {
public:
    ShadowCatcher(const FrameScene& scene, const Sun& sun, const Sky& sky);

    // Does the transparent film take this camera sample (it sees the sky or the ground)?
    static bool takes(const Hit& first_hit, bool first_found) {
        return !first_found || first_hit.part == HitPart::Ground;
    }
    // The sample's alpha: 0 on the sky, the occlusion in [0, 1] on the ground. `rays` counts
    // the shadow rays traced.
    float alpha(const CameraRay& ray, const Hit& first_hit, bool first_found, Sampler& sampler,
                std::uint32_t& rays) const;

    float unoccluded_irradiance() const { return m_sun_e + m_sky_e; }

private:
    const FrameScene& m_scene;
    const Sun& m_sun;
    const Sky& m_sky;
    float m_sun_e = 0.0f, m_sky_e = 0.0f;  // unoccluded luminance irradiance on the ground
    Distribution2D m_sky_directions;       // ∝ sky luminance over the cosine-warped hemisphere
};

}  // namespace iamatree::render
