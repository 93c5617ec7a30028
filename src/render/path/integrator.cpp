#include "render/path/integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/path/frame_scene.h"
#include "render/path/lights.h"
#include "render/path/sampler.h"

namespace iamatree::render {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

float power_heuristic(float a, float b) {  // w = a² / (a² + b²)
    const float a2 = a * a, b2 = b * b;
    return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

Vec3f clamp_max(const Vec3f& c, float limit) {
    const float m = std::max(c.r, std::max(c.g, c.b));
    return limit > 0.0f && m > limit ? c * (limit / m) : c;
}

// Ray origin lifted off the surface on the side of `dir`, so the new ray cannot re-hit it.
// Inlined (GCC made it a call with its arguments on the stack, 1.3 calls per camera sample).
[[gnu::always_inline]] inline Vec3f offset_origin(const Vec3f& p, const Vec3f& n,
                                                  const Vec3f& dir) {
    const float scale =
        1e-4f * (1.0f + std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z))));
    return p + (glm::dot(dir, n) >= 0.0f ? n : -n) * scale;
}
}  // namespace

PathResult Integrator::trace(const Vec3f& origin, const Vec3f& direction, float time,
                             const Hit& first_hit, bool first_found, Sampler& sampler,
                             const Vec3f& view_axis) const {
    PathResult out;
    const LightSampling mode = m_settings.light_sampling;
    const bool use_nee = mode != LightSampling::BsdfOnly;
    // The sky's strategies: NEE (shadow ray towards a sampled sky direction) and/or BSDF rays.
    const bool sky_nee = !m_sky.black() && (mode == LightSampling::NeeOnly ||
                                            (mode == LightSampling::Mis && m_settings.sky_nee));
    Vec3f beta(1.0f);
    Vec3f org = origin, dir = direction;  // every ray of the path at the camera ray's time
    float prev_bsdf_pdf = 0.0f;

    for (int depth = 0;; ++depth) {
        Hit next;  // the camera ray's hit is the caller's: read in place, not copied
        ++out.rays;
        const bool found = depth == 0 ? first_found : m_scene.intersect(org, dir, kInf, next, time);
        const Hit& hit = depth == 0 ? first_hit : next;
        if (!found) {
            // Escaped: the sky and (inside the disc) the sun. Seen directly from the camera they
            // have no competing strategy; after a bounce, NEE sampled them too, so weight by MIS.
            const Vec3f sky = m_sky.radiance(dir), sun = m_sun.radiance(dir);
            Vec3f add(0.0f);
            if (depth == 0 || mode == LightSampling::BsdfOnly) {
                add = sky + sun;
            } else if (mode == LightSampling::Mis) {
                add = sky_nee ? sky * power_heuristic(prev_bsdf_pdf, m_sky.pdf(dir)) : sky;
                if (m_sun.contains(dir)) add += sun * power_heuristic(prev_bsdf_pdf, m_sun.pdf());
            }
            Vec3f c = beta * add;
            if (depth > 1) c = clamp_max(c, m_settings.indirect_clamp);
            out.radiance += c;
            break;
        }
        const Vec3f p = org + dir * hit.t;
        const Vec3f wo = -dir;
        const Vec3f n = glm::dot(hit.ng, wo) >= 0.0f ? hit.ng : -hit.ng;  // faces the incoming ray
        // The shading normal on n's side; where the view grazes the mesh so that wo falls below
        // it (a silhouette facet), the facet's own normal.
        Vec3f ns = glm::dot(hit.ns, n) >= 0.0f ? hit.ns : -hit.ns;
        if (!(glm::dot(ns, wo) > 0.0f)) ns = n;
        const bool smooth = ns != n;
        // With a smooth normal, a direction must lie on the same side of the facet as of the
        // shading normal, or the ray would start inside the tube (no light can come that way).
        auto consistent = [&](const Vec3f& wi) {
            return !smooth || ((glm::dot(wi, n) > 0.0f) == (glm::dot(wi, ns) > 0.0f));
        };
        // The material's prepared lobes (the constructor's work, but per frame, not per vertex)
        // with this vertex's frame and, on a leaf, its own albedo.
        const auto material = static_cast<std::size_t>(hit.material);
        Bsdf bsdf = m_lobes[material];
        bsdf.set_frame(ns);
        if (hit.part == HitPart::Leaf) bsdf.set_albedo(m_materials[material], hit.albedo);
        if (depth == 0) {
            out.hit = true;
            out.albedo = bsdf.albedo();
            out.normal = ns;
            out.depth = hit.t * glm::dot(dir, view_axis);
        }
        const BsdfOutgoing bsdf_wo = bsdf.outgoing(wo);  // shared by the NEE queries and sample
        // The vertex's four pairs of sampler.h at fixed dimensions; a pair no strategy uses here
        // (the sky's, when the sky has no NEE) is not computed.
        const std::uint32_t base = kCameraDims + kVertexDims * static_cast<std::uint32_t>(depth);
        Vec2f u_sun(0.0f), u_sky(0.0f);
        if (use_nee && m_sun.enabled()) {
            sampler.set_dimension(base);
            u_sun = sampler.next2();
        }
        if (use_nee && sky_nee) {
            sampler.set_dimension(base + 2);
            u_sky = sampler.next2();
        }
        sampler.set_dimension(base + 4);
        const Vec2f u_bsdf = sampler.next2();
        const float u_lobe = sampler.next();  // base + 6; the roulette's base + 7 only if used
        const bool last = depth + 1 >= m_settings.max_depth;

        // Next-event estimation: one sun and one sky sample. At the last vertex no BSDF ray
        // follows, so NEE carries the full weight there.
        if (use_nee) {
            Vec3f nee(0.0f);
            auto add_light = [&](const LightSample& ls, bool is_sun) {
                if (!(ls.pdf > 0.0f) || !consistent(ls.wi)) return;
                const Vec3f f = bsdf.eval(bsdf_wo, ls.wi);
                if (f.r <= 0.0f && f.g <= 0.0f && f.b <= 0.0f) return;
                ++out.rays;
                if (m_scene.occluded(offset_origin(p, n, ls.wi), ls.wi, kInf, time)) return;
                float w = 1.0f;
                if (mode == LightSampling::Mis && !last)
                    w = power_heuristic(ls.pdf, bsdf.pdf(bsdf_wo, ls.wi));
                // A sky sample inside the sun disc still counts as sky: the two are separate
                // lights.
                (void)is_sun;
                nee += f * ls.radiance * (w / ls.pdf);
            };
            if (m_sun.enabled()) add_light(m_sun.sample(u_sun), true);
            if (sky_nee) add_light(m_sky.sample(u_sky), false);
            Vec3f c = beta * nee;
            if (depth > 0) c = clamp_max(c, m_settings.indirect_clamp);
            out.radiance += c;
        }
        if (last && mode != LightSampling::BsdfOnly) break;

        BsdfSample bs;
        if (!bsdf.sample(bsdf_wo, u_lobe, u_bsdf, bs) || !consistent(bs.wi)) break;
        beta *= bs.weight;
        prev_bsdf_pdf = bs.pdf;
        org = offset_origin(p, n, bs.wi);
        dir = bs.wi;
        if (last) {  // BSDF-only estimator: the final bounce may still escape to a light
            Hit h2;
            ++out.rays;
            if (!m_scene.intersect(org, dir, kInf, h2, time))
                out.radiance += clamp_max(beta * (m_sky.radiance(dir) + m_sun.radiance(dir)),
                                          m_settings.indirect_clamp);
            break;
        }
        if (depth >= 2) {  // Russian roulette: continue with p = min(0.95, max β), β /= p
            const float q = std::min(0.95f, std::max(beta.r, std::max(beta.g, beta.b)));
            sampler.set_dimension(base + 7);
            if (sampler.next() >= q) break;
            beta /= q;
        }
    }
    return out;
}

}  // namespace iamatree::render
