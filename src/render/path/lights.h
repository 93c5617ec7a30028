#pragma once
// Distant lights: the sun (a disc of given angular diameter) and the sky (constant, gradient
// or an equirectangular environment). Both are sampled for next-event estimation and both can
// be hit by BSDF-sampled rays that escape; the integrator weights the two with MIS.
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace iamatree::render {

struct LightSample {
    Vec3f wi{0.0f};  // unit direction towards the light
    Vec3f radiance{0.0f};
    float pdf = 0.0f;  // solid-angle density of wi
};

class Sun {
public:
    explicit Sun(const scene::Sun& desc);
    bool enabled() const { return m_enabled; }
    // Uniform direction in the cone: cosθ = 1 - u0 (1 - cosθmax), φ = 2π u1; pdf = 1/Ω,
    // Ω = 2π (1 - cosθmax).
    LightSample sample(Vec2f u) const;
    // Radiance seen along w (0 outside the disc) and the pdf sample() would give to w.
    Vec3f radiance(const Vec3f& w) const { return contains(w) ? m_radiance : Vec3f(0.0f); }
    bool contains(const Vec3f& w) const {
        return m_enabled && glm::dot(w, m_direction) >= m_cos_max;
    }
    float pdf() const { return m_pdf; }
    Vec3f direction() const { return m_direction; }

private:
    bool m_enabled = false;
    Vec3f m_direction{0, 0, 1}, m_tangent{1, 0, 0}, m_bitangent{0, 1, 0};
    float m_cos_max = 1.0f, m_pdf = 0.0f;
    Vec3f m_radiance{0.0f};  // L = E / (π sin²θmax): a plane facing the sun receives exactly E
};

// Piecewise-constant 2D distribution over a grid (rows = θ bands, columns = φ bands), sampled
// in O(1) with an alias table (Vose) over the cells, then uniformly inside the chosen cell.
class Distribution2D {
public:
    Distribution2D() = default;
    Distribution2D(const std::vector<float>& weights, int nu, int nv);
    // Returns (u, v) in [0,1)² and the density of (u, v) with respect to area in [0,1]².
    Vec2f sample(Vec2f rnd, float& pdf) const;
    float pdf(Vec2f uv) const;
    bool valid() const { return m_total > 0.0f; }

private:
    int m_nu = 0, m_nv = 0;
    std::vector<float> m_cell;       // m_nv × m_nu weights
    std::vector<float> m_threshold;  // alias table: keep cell i if fraction < threshold[i]
    std::vector<std::uint32_t> m_alias;
    float m_total = 0.0f;
};

class Sky {
public:
    // Reads the environment EXR; throws an input error. With ground_below, directions under the
    // horizon are left to BSDF sampling (pdf 0 there): the ground plane hides them anyway.
    explicit Sky(const scene::Sky& desc, bool ground_below = false);
    Vec3f radiance(const Vec3f& w) const;
    // Importance sampled by luminance·sinθ over an equirectangular grid (the environment's own
    // pixels, or a 64×32 tabulation of the constant/gradient sky).
    LightSample sample(Vec2f u) const;
    float pdf(const Vec3f& w) const;
    bool black() const { return !m_distribution.valid(); }
    bool is_environment() const { return m_kind == Kind::Environment; }

private:
    Vec2f direction_to_uv(const Vec3f& w) const;
    Vec3f uv_to_direction(Vec2f uv) const;
    enum class Kind { Constant, Gradient, Environment } m_kind = Kind::Constant;
    Vec3f m_constant{0.0f}, m_zenith{0.0f}, m_horizon{0.0f}, m_ground{0.0f};
    float m_rotation = 0.0f;  // radians about +Z
    int m_width = 0, m_height = 0;
    std::vector<Vec3f> m_pixels;  // environment, scaled by intensity
    Distribution2D m_distribution;
};

}  // namespace iamatree::render
