#pragma once
// BSDFs in a local shading frame (z = shading normal, on the side the ray came from):
//   Diffuse:  f = ρ/π
//   Layered (bark): GGX microfacet dielectric specular over diffuse,
//             f = w_s c_s D G F(wo·h) / (4 cosθo cosθi) + (1 - w_s F(cosθo)) ρ/π
//             (Schlick F with F0 = ((ior-1)/(ior+1))², Smith G, α = roughness²)
//   Leaf (thin translucent sheet): f = ρ_r/π on the viewer's side, ρ_t/π on the other side,
//             ρ_r = albedo·(1 - t), ρ_t = albedo·t·transmission_color, t = transmission_weight.
#include "core/math.h"

namespace iamatree::render {

enum class BsdfKind { Diffuse, Layered, Leaf };

// A resolved material (scene::Material mapped to what the BSDFs need).
struct MaterialParams {
    BsdfKind kind = BsdfKind::Diffuse;
    Vec3f base_color{0.8f};          // leaves: replaced by the per-leaf albedo
    float base_weight = 1.0f;
    float specular_weight = 0.0f;
    Vec3f specular_color{1.0f};
    float alpha = 0.25f;             // GGX α = specular_roughness²
    float f0 = 0.04f;
    float transmission = 0.0f;       // leaves: fraction of the albedo transmitted
    Vec3f transmission_color{1.0f};
    int mask = -1;                   // leaf opacity mask index, -1 = analytic leaf outline
    float opacity = 1.0f;
};

struct BsdfSample {
    Vec3f wi{0.0f};      // world space
    Vec3f weight{0.0f};  // f·|cosθi| / pdf
    float pdf = 0.0f;
};

class Bsdf {
public:
    // n: unit shading normal facing wo (the direction back towards the previous vertex).
    Bsdf(const MaterialParams& m, const Vec3f& albedo, const Vec3f& n);
    // f·|cosθi| for world directions wo, wi.
    Vec3f eval(const Vec3f& wo, const Vec3f& wi) const;
    float pdf(const Vec3f& wo, const Vec3f& wi) const;
    // u0 picks the lobe, (u1, u2) the direction. Returns false if no direction was produced.
    bool sample(const Vec3f& wo, float u0, Vec2f u, BsdfSample& out) const;
    Vec3f albedo() const { return m_diffuse + m_transmit; }

private:
    Vec3f to_local(const Vec3f& v) const { return {glm::dot(v, m_t), glm::dot(v, m_b), glm::dot(v, m_n)}; }
    Vec3f to_world(const Vec3f& v) const { return m_t * v.x + m_b * v.y + m_n * v.z; }
    float spec_probability(float cos_o) const;
    BsdfKind m_kind;
    Vec3f m_n, m_t, m_b;
    Vec3f m_diffuse{0.0f}, m_transmit{0.0f}, m_spec_color{0.0f};
    float m_spec_weight = 0.0f, m_alpha = 0.25f, m_f0 = 0.04f, m_p_transmit = 0.0f;
};

}  // namespace iamatree::render
