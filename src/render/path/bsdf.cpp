#include "render/path/bsdf.h"
#include "render/path/shading_math.h"

#include <algorithm>
#include <cmath>

namespace iamatree::render {
namespace {

// Cosine-weighted hemisphere (Malley): concentric disc mapped up; pdf = cosθ/π.
Vec3f cosine_hemisphere(Vec2f u) {
    const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
    float r = 0.0f, phi = 0.0f;
    if (a != 0.0f || b != 0.0f) {
        if (a * a > b * b) { r = a; phi = (kPiF / 4.0f) * (b / a); }
        else { r = b; phi = (kPiF / 2.0f) - (kPiF / 4.0f) * (a / b); }
    }
    const float x = r * std::cos(phi), y = r * std::sin(phi);
    return {x, y, std::sqrt(std::max(0.0f, 1.0f - x * x - y * y))};
}

float schlick(float f0, float cos_t) {  // F = F0 + (1-F0)(1-cosθ)^5
    const float m = std::clamp(1.0f - cos_t, 0.0f, 1.0f);
    const float m2 = m * m;
    return f0 + (1.0f - f0) * m2 * m2 * m;
}

float ggx_d(float cos_h, float a2) {  // D = α² / (π (cos²θh (α²-1) + 1)²)
    const float d = cos_h * cos_h * (a2 - 1.0f) + 1.0f;
    return a2 / (kPiF * d * d);
}

float smith_g1(float cos_t, float a2) {  // G1 = 2cosθ / (cosθ + sqrt(α² + (1-α²)cos²θ))
    return 2.0f * cos_t / (cos_t + std::sqrt(a2 + (1.0f - a2) * cos_t * cos_t));
}
}  // namespace

Bsdf::Bsdf(const MaterialParams& m, const Vec3f& albedo, const Vec3f& n) : m_kind(m.kind), m_n(n) {
    orthonormal_basis(n, m_t, m_b);
    const Vec3f base = glm::clamp(albedo * m.base_weight, Vec3f(0.0f), Vec3f(1.0f));
    switch (m_kind) {
        case BsdfKind::Diffuse:
            m_diffuse = base;
            break;
        case BsdfKind::Layered:
            m_diffuse = base;
            m_spec_weight = std::clamp(m.specular_weight, 0.0f, 1.0f);
            m_spec_color = m.specular_color;
            m_alpha = std::max(m.alpha, 1e-3f);
            m_f0 = m.f0;
            break;
        case BsdfKind::Leaf: {
            const float t = std::clamp(m.transmission, 0.0f, 1.0f);
            m_diffuse = base * (1.0f - t);
            m_transmit = base * t * m.transmission_color;
            const float lr = luminance(m_diffuse), lt = luminance(m_transmit);
            m_p_transmit = lr + lt > 0.0f ? lt / (lr + lt) : 0.0f;
            break;
        }
    }
}

float Bsdf::spec_probability(float cos_o) const {
    if (m_spec_weight <= 0.0f) return 0.0f;
    const float s = m_spec_weight * schlick(m_f0, cos_o);
    const float d = luminance(m_diffuse) * (1.0f - s);
    return std::clamp(s / std::max(s + d, 1e-6f), 0.1f, 0.9f);
}

Vec3f Bsdf::eval(const Vec3f& wo_w, const Vec3f& wi_w) const {
    const Vec3f wo = to_local(wo_w), wi = to_local(wi_w);
    if (wo.z <= 0.0f) return Vec3f(0.0f);
    if (m_kind == BsdfKind::Leaf)
        return (wi.z > 0.0f ? m_diffuse : m_transmit) * (std::fabs(wi.z) * kInvPi);
    if (wi.z <= 0.0f) return Vec3f(0.0f);
    Vec3f f = m_diffuse * kInvPi;
    if (m_kind == BsdfKind::Layered && m_spec_weight > 0.0f) {
        f *= 1.0f - m_spec_weight * schlick(m_f0, wo.z);
        const Vec3f h = glm::normalize(wo + wi);
        const float a2 = m_alpha * m_alpha;
        const float F = schlick(m_f0, glm::dot(wo, h));
        const float spec = ggx_d(h.z, a2) * smith_g1(wo.z, a2) * smith_g1(wi.z, a2) * F / (4.0f * wo.z * wi.z);
        f += m_spec_color * (m_spec_weight * spec);
    }
    return f * wi.z;
}

float Bsdf::pdf(const Vec3f& wo_w, const Vec3f& wi_w) const {
    const Vec3f wo = to_local(wo_w), wi = to_local(wi_w);
    if (wo.z <= 0.0f) return 0.0f;
    if (m_kind == BsdfKind::Leaf)
        return (wi.z > 0.0f ? 1.0f - m_p_transmit : m_p_transmit) * std::fabs(wi.z) * kInvPi;
    if (wi.z <= 0.0f) return 0.0f;
    const float p_spec = spec_probability(wo.z);
    float p = (1.0f - p_spec) * wi.z * kInvPi;
    if (p_spec > 0.0f) {
        // pdf(wi) = D(h) cosθh / (4 |wo·h|)
        const Vec3f h = glm::normalize(wo + wi);
        const float a2 = m_alpha * m_alpha;
        p += p_spec * ggx_d(h.z, a2) * h.z / (4.0f * std::max(glm::dot(wo, h), 1e-6f));
    }
    return p;
}

bool Bsdf::sample(const Vec3f& wo_w, float u0, Vec2f u, BsdfSample& out) const {
    const Vec3f wo = to_local(wo_w);
    if (wo.z <= 0.0f) return false;
    Vec3f wi;
    if (m_kind == BsdfKind::Leaf) {
        wi = cosine_hemisphere(u);
        if (u0 < m_p_transmit) wi.z = -wi.z;
    } else {
        const float p_spec = spec_probability(wo.z);
        if (u0 < p_spec) {
            // GGX half vector: cos²θh = (1-u) / (1 + (α²-1)u), φ = 2πu'
            const float a2 = m_alpha * m_alpha;
            const float cos2 = (1.0f - u.x) / (1.0f + (a2 - 1.0f) * u.x);
            const float cos_h = std::sqrt(std::max(0.0f, cos2));
            const float sin_h = std::sqrt(std::max(0.0f, 1.0f - cos2));
            const float phi = 2.0f * kPiF * u.y;
            const Vec3f h(sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h);
            wi = 2.0f * glm::dot(wo, h) * h - wo;
            if (wi.z <= 0.0f) return false;
        } else {
            wi = cosine_hemisphere(u);
        }
    }
    if (wi.z == 0.0f) return false;
    out.wi = to_world(wi);
    out.pdf = pdf(wo_w, out.wi);
    if (!(out.pdf > 0.0f)) return false;
    out.weight = eval(wo_w, out.wi) / out.pdf;
    return true;
}

}  // namespace iamatree::render
