#pragma once
// BSDFs in a local shading frame (z = shading normal, on the side the ray came from). One class,
// the OpenPBR base substrate reduced to what the trees need (docs/RENDERING.md, "Materials"):
//
//   f = M f_metal + (1 - M) f_dielectric,                      M = base_metalness
//   f_metal      = F82(wo·h) D G / (4 cosθo cosθi)           GGX conductor; Schlick F with
//                  F0 = base_weight·base_color, tinted towards specular_color near grazing
//                  (OpenPBR's F82-tint: F(1/7) = specular_color·F_Schlick(1/7))
//                + F_ms (1-E(μo))(1-E(μi)) / (π(1-Ē))     multiple scattering (Kulla–Conty),
//                  so a white metal reflects 1 at any roughness
//   f_dielectric = w_s c_s F(wo·h) D G / (4 cosθo cosθi)     GGX dielectric layer (w_s, c_s =
//                  specular_weight, specular_color; Schlick F, F0 = ((ior-1)/(ior+1))²)
//                + (1 - w_s F(cosθo)) (f_r + f_t)           the sheet/base under it
//   f_r: diffuse reflection, Lambert ρ_r/π, or EON (energy-preserving Oren–Nayar, Portsmouth
//        et al. 2024, the OpenPBR diffuse) with σ = base_diffuse_roughness
//   f_t: thin-walled only (Leaf): Lambertian transmission ρ_t/π to the other side
//   Solid:       ρ_r = mix(albedo, subsurface_color, S)             S = subsurface_weight
//   Thin-walled: ρ_r = albedo (1-t)(1-S),  ρ_t = albedo t c_t (1-S) + S subsurface_color
//                t, c_t = transmission_weight, transmission_color; albedo = per-leaf Munsell
//                albedo (or base_color) times base_weight.
// Height-correlated Smith G2, α = specular_roughness² shared by both GGX lobes, visible-normal
// sampling (Dupuy & Benyoub 2023). The dielectric layer is single scattering (it loses 1 - E(μ),
// small since its F is small); the metal is compensated. Lobe flags are precomputed, so Lambert
// and plain Leaf evaluate as cheaply as before.
#include "core/math.h"

namespace iamatree::render {

enum class BsdfKind { Diffuse, Layered, Leaf };  // Leaf = thin-walled (two-sided); others one-sided

// A resolved material (scene::Material mapped to what the BSDFs need).
struct MaterialParams {
    BsdfKind kind = BsdfKind::Diffuse;
    Vec3f base_color{0.8f};  // leaves: replaced by the per-leaf albedo
    float base_weight = 1.0f;
    float metalness = 0.0f;          // base_metalness
    float diffuse_roughness = 0.0f;  // base_diffuse_roughness (EON σ)
    float specular_weight = 0.0f;
    Vec3f specular_color{1.0f};
    float alpha = 0.25f;  // GGX α = specular_roughness²
    float f0 = 0.04f;
    float transmission = 0.0f;  // leaves: fraction of the albedo transmitted
    Vec3f transmission_color{1.0f};
    float subsurface = 0.0f;  // subsurface_weight
    Vec3f subsurface_color{0.8f};
    int mask = -1;  // leaf opacity mask index, -1 = analytic leaf outline
    float opacity = 1.0f;
};

struct BsdfSample {
    Vec3f wi{0.0f};      // world space
    Vec3f weight{0.0f};  // f·|cosθi| / pdf
    float pdf = 0.0f;
};

// What every query of one vertex's BSDF shares: the terms that depend on wo alone (the
// vertex's NEE eval and pdf and its BSDF sample all use the same wo). Bsdf::outgoing makes it;
// the queries give the same bits as computing each term where it is used.
struct BsdfOutgoing {
    Vec3f world{0.0f};        // wo
    Vec3f local{0.0f};        // wo in the shading frame, z = cosθo (all of it only for the general
                              // path: Lambert / plain sheet needs only z)
    float p_spec = 0.0f;      // probability of sampling a GGX lobe
    float layer = 1.0f;       // 1 - w_s F(cosθo): what the dielectric layer lets through
    float lambda = 0.0f;      // Smith Λ(wo)
    float g1 = 0.0f;          // Smith G1(wo)
    float metal_e_ss = 0.0f;  // E(μo) of the metal's GGX lobe
};

class Bsdf {
public:
    // n: unit shading normal facing wo (the direction back towards the previous vertex).
    Bsdf(const MaterialParams& m, const Vec3f& albedo, const Vec3f& n);
    // The same in steps, for the path loop: a material's lobes with albedo = base_color and no
    // frame yet, made once per material; at a vertex, a copy of it gets the shading frame and,
    // for a per-leaf albedo, its albedo. Every field gets the bits the constructor above gives
    // it (the same expressions), for a fraction of its cost per vertex.
    explicit Bsdf(const MaterialParams& m);
    void set_frame(const Vec3f& n);
    void set_albedo(const MaterialParams& m, const Vec3f& albedo);  // m: the one it was made from
    BsdfOutgoing outgoing(const Vec3f& wo) const;
    // f·|cosθi| for world directions wo, wi.
    Vec3f eval(const BsdfOutgoing& wo, const Vec3f& wi) const;
    float pdf(const BsdfOutgoing& wo, const Vec3f& wi) const;
    // u0 picks the lobe, (u1, u2) the direction. Returns false if no direction was produced.
    bool sample(const BsdfOutgoing& wo, float u0, Vec2f u, BsdfSample& out) const;
    // The same for a single query.
    Vec3f eval(const Vec3f& wo, const Vec3f& wi) const { return eval(outgoing(wo), wi); }
    float pdf(const Vec3f& wo, const Vec3f& wi) const { return pdf(outgoing(wo), wi); }
    bool sample(const Vec3f& wo, float u0, Vec2f u, BsdfSample& out) const {
        return sample(outgoing(wo), u0, u, out);
    }
    // Albedo AOV: diffuse reflection + transmission + metal F0.
    Vec3f albedo() const { return m_diffuse + m_transmit + m_metal_f0 * m_metal; }

private:
    Vec3f to_local(const Vec3f& v) const {
        return {glm::dot(v, m_t), glm::dot(v, m_b), glm::dot(v, m_n)};
    }
    Vec3f to_world(const Vec3f& v) const { return m_t * v.x + m_b * v.y + m_n * v.z; }
    float spec_probability(float cos_o) const;
    Vec3f eval_local(const BsdfOutgoing& wo, const Vec3f& wi) const;  // general path, wo.z > 0
    float pdf_reflect(const BsdfOutgoing& wo, float cos_i, float cos_h) const;  // cos_i > 0
    Vec3f spec_f(const BsdfOutgoing& wo, const Vec3f& wi) const;  // both GGX lobes, no cosθi
    Vec3f diffuse_f(const Vec3f& wo, const Vec3f& wi) const;      // f_r (Lambert or EON), wi.z > 0
    BsdfKind m_kind;
    bool m_has_spec = false;  // a GGX lobe (dielectric layer or metal) is present
    bool m_rough = false;     // EON instead of Lambert
    Vec3f m_n, m_t, m_b;
    Vec3f m_diffuse{0.0f}, m_transmit{0.0f};  // ρ_r, ρ_t, already times (1 - M)
    Vec3f m_spec_color{0.0f};                 // (1 - M) w_s c_s
    Vec3f m_metal_f0{0.0f}, m_metal_b{0.0f};  // F82-tint Schlick: F = F_s(μ) - b μ (1-μ)^6
    Vec3f m_ms{0.0f};  // EON multiple-scattering albedo, (1 - M) ρ_ms / (1 - Ē)
    float m_metal = 0.0f;
    float m_spec_weight = 0.0f, m_alpha = 0.25f, m_f0 = 0.04f, m_p_transmit = 0.0f;
    float m_sigma = 0.0f, m_on_a = 1.0f;
    Vec3f m_metal_ms{0.0f};          // M F_ms / (π (1 - Ē)), Kulla–Conty
    float m_metal_ms_albedo = 0.0f;  // M lum(F_ms), for the lobe choice
    int m_ms_row = 0;                // E(μ, r) table row and blend for this α
    float m_ms_w = 0.0f;
    float metal_albedo_ss(float mu) const;       // E(μ) of the GGX lobe at F = 1
    void set_material(const MaterialParams& m);  // the terms that do not depend on the albedo
};

// Builds the GGX albedo table the metal's multiple-scattering lobe uses (once per process; the
// first metal Bsdf would do it otherwise). material_params calls it for metallic materials.
void warm_up_bsdf_tables();

}  // namespace iamatree::render
