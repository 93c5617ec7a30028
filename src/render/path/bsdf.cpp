#include "render/path/bsdf.h"

#include <algorithm>
#include <cmath>

#include "render/path/fast_trig.h"
#include "render/path/shading_math.h"

namespace iamatree::render {
namespace {

// Cosine-weighted hemisphere (Malley): concentric disc mapped up; pdf = cosθ/π. Inlined: as a
// call, its Vec3f came back through the stack (two 4-byte stores read by one 8-byte load, a
// store-forwarding stall that perf put on its `ret`).
[[gnu::always_inline]] inline Vec3f cosine_hemisphere(Vec2f u) {
    const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
    float r = 0.0f, turns = 0.0f;  // φ = 2π·turns
    if (a != 0.0f || b != 0.0f) {
        // φ = (π/4)(b/a) where |a| > |b|, else π/2 - (π/4)(a/b): one division of selected
        // operands, no branch (which half is random: a misprediction every other sample).
        const bool a_major = a * a > b * b;
        r = select(a_major, a, b);
        const float ratio = select(a_major, b, a) / r;
        turns = select(a_major, 0.125f * ratio, 0.25f - 0.125f * ratio);
    }
    float sin_p, cos_p;
    sincos_turns(turns, sin_p, cos_p);
    const float x = r * cos_p, y = r * sin_p;
    return {x, y, std::sqrt(std::max(0.0f, 1.0f - x * x - y * y))};
}

float pow5(float m) {
    const float m2 = m * m;
    return m2 * m2 * m;
}

float schlick(float f0, float cos_t) {  // F = F0 + (1-F0)(1-cosθ)^5
    return f0 + (1.0f - f0) * pow5(std::clamp(1.0f - cos_t, 0.0f, 1.0f));
}

float ggx_d(float cos_h, float a2) {  // D = α² / (π (cos²θh (α²-1) + 1)²)
    const float d = cos_h * cos_h * (a2 - 1.0f) + 1.0f;
    return a2 / (kPiF * d * d);
}

// G1 = 1 / (1 + Λ) = 2cosθ / (cosθ + sqrt(α² + (1-α²)cos²θ))
float smith_g1(float cos_t, float a2) {
    return 2.0f * cos_t / (cos_t + std::sqrt(a2 + (1.0f - a2) * cos_t * cos_t));
}

float smith_lambda(float cos_t, float a2) {  // Λ = (sqrt(α² + (1-α²)cos²θ) / cosθ - 1) / 2
    return 0.5f * (std::sqrt(a2 + (1.0f - a2) * cos_t * cos_t) / cos_t - 1.0f);
}

// Visible GGX normal for view v (v.z > 0), isotropic α: spherical caps (Dupuy & Benyoub 2023).
// Density D_v(h) = G1(v) max(0, v·h) D(h) / v.z.
Vec3f sample_vndf(const Vec3f& v, float alpha, Vec2f u) {
    const Vec3f vs = glm::normalize(Vec3f(alpha * v.x, alpha * v.y, v.z));
    float sin_p, cos_p;
    sincos_turns(u.x, sin_p, cos_p);  // φ = 2π u.x
    const float z = (1.0f - u.y) * (1.0f + vs.z) - vs.z;
    const float s = std::sqrt(std::clamp(1.0f - z * z, 0.0f, 1.0f));
    const Vec3f hs = Vec3f(s * cos_p, s * sin_p, z) + vs;
    return glm::normalize(Vec3f(alpha * hs.x, alpha * hs.y, std::max(hs.z, 0.0f)));
}

// EON (Portsmouth, Kutz, Hill 2024, "EON: A practical energy-preserving rough diffuse BRDF"),
// the OpenPBR diffuse: Fujii's Oren–Nayar single scattering plus an analytic multiple-scattering
// lobe that restores the energy it loses (a white EON surface reflects 1).
constexpr float kFon1 = 0.5f - 2.0f / (3.0f * kPiF);
constexpr float kFon2 = 2.0f / 3.0f - 28.0f / (15.0f * kPiF);
float eon_albedo(float mu, float sigma) {  // directional albedo of the FON lobe at ρ = 1 (fit)
    const float m = 1.0f - mu;
    const float g =
        m * (0.0571085289f + m * (0.491881867f + m * (-0.332181442f + m * 0.0714429953f)));
    return (1.0f + sigma * g) / (1.0f + kFon1 * sigma);
}

// 1/7: where OpenPBR's F82-tint pins F to specular_color·F_Schlick.
constexpr float kMuBar = 1.0f / 7.0f;

// Directional albedo E(μ, r) of the GGX lobe with F = 1 (single scattering, our D and G2) on a
// 32×32 grid of μ = cosθo and r = sqrt(α), and its cosine-weighted average Ē(r) = 2∫E μ dμ; for
// the metal's multiple-scattering lobe (Kulla & Conty 2017). Built once per process (a few ms,
// deterministic stratified visible-normal quadrature), read-only afterwards.
constexpr int kTableN = 32;
struct GgxAlbedoTable {
    float e[kTableN][kTableN];  // [r][μ]
    float avg[kTableN];
};

const GgxAlbedoTable& ggx_albedo_table() {
    static const GgxAlbedoTable table = [] {
        GgxAlbedoTable t{};
        constexpr int ns = 32;  // ns² stratified samples per entry
        for (int ir = 0; ir < kTableN; ++ir) {
            const float r = static_cast<float>(ir) / (kTableN - 1);
            const float alpha = std::max(r * r, 1e-3f), a2 = alpha * alpha;
            for (int im = 0; im < kTableN; ++im) {
                const float mu = std::max(static_cast<float>(im) / (kTableN - 1), 1e-3f);
                const Vec3f wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
                double sum = 0.0;
                for (int i = 0; i < ns; ++i)
                    for (int j = 0; j < ns; ++j) {
                        const Vec2f u((i + 0.5f) / ns, (j + 0.5f) / ns);
                        const Vec3f h = sample_vndf(wo, alpha, u);
                        const Vec3f wi = 2.0f * glm::dot(wo, h) * h - wo;
                        if (wi.z <= 0.0f) continue;
                        // weight = f cosθi / pdf = G2 / G1(wo)
                        sum += (1.0f + smith_lambda(wo.z, a2)) /
                               (1.0f + smith_lambda(wo.z, a2) + smith_lambda(wi.z, a2));
                    }
                t.e[ir][im] = static_cast<float>(sum / (ns * ns));
            }
            double avg = 0.0;  // trapezoid of 2 E(μ) μ
            for (int im = 0; im + 1 < kTableN; ++im) {
                const double m0 = static_cast<double>(im) / (kTableN - 1),
                             m1 = static_cast<double>(im + 1) / (kTableN - 1);
                avg += (t.e[ir][im] * m0 + t.e[ir][im + 1] * m1) * (m1 - m0);
            }
            t.avg[ir] = static_cast<float>(std::min(avg, 1.0));
        }
        return t;
    }();
    return table;
}

// E(μ) on the row pair (row, row + 1) blended by w.
float ggx_albedo(const GgxAlbedoTable& t, int row, float w, float mu) {
    const float x = std::clamp(mu, 0.0f, 1.0f) * (kTableN - 1);
    const int i = std::min(static_cast<int>(x), kTableN - 2);
    const float f = x - static_cast<float>(i);
    const float a = t.e[row][i] + (t.e[row][i + 1] - t.e[row][i]) * f;
    const float b = t.e[row + 1][i] + (t.e[row + 1][i + 1] - t.e[row + 1][i]) * f;
    return a + (b - a) * w;
}
}  // namespace

void warm_up_bsdf_tables() { (void)ggx_albedo_table(); }

float Bsdf::metal_albedo_ss(float mu) const {
    return ggx_albedo(ggx_albedo_table(), m_ms_row, m_ms_w, mu);
}

Bsdf::Bsdf(const MaterialParams& m, const Vec3f& albedo, const Vec3f& n) : m_kind(m.kind) {
    set_frame(n);
    set_material(m);
    set_albedo(m, albedo);
}

Bsdf::Bsdf(const MaterialParams& m) : m_kind(m.kind) {
    set_material(m);
    set_albedo(m, m.base_color);
}

// Out of line: inlined, trace's extra live values cost more spills than the call.
void Bsdf::set_frame(const Vec3f& n) {
    m_n = n;
    orthonormal_basis(n, m_t, m_b);
}

void Bsdf::set_material(const MaterialParams& m) {
    m_kind = m.kind;
    const float metal = std::clamp(m.metalness, 0.0f, 1.0f);
    if (metal > 0.0f) {
        m_metal = metal;
        m_has_spec = true;
    }
    m_alpha = std::max(m.alpha, 1e-3f);
    if (metal > 0.0f) {  // the E(μ, r) table row pair and blend for this α
        const float x = std::sqrt(m_alpha) * (kTableN - 1);
        m_ms_row = std::min(static_cast<int>(x), kTableN - 2);
        m_ms_w = std::min(x - static_cast<float>(m_ms_row), 1.0f);
    }
    if (m.specular_weight > 0.0f && m_kind != BsdfKind::Diffuse) {
        m_spec_weight = std::min(m.specular_weight, 1.0f);
        m_spec_color = m.specular_color * (m_spec_weight * (1.0f - metal));
        m_f0 = m.f0;
        m_has_spec = true;
    }
    if (m.diffuse_roughness > 0.0f) {
        m_rough = true;
        m_sigma = std::min(m.diffuse_roughness, 1.0f);
        m_on_a = 1.0f / (1.0f + kFon1 * m_sigma);
    }
}

void Bsdf::set_albedo(const MaterialParams& m, const Vec3f& albedo) {
    Vec3f base = glm::clamp(albedo * m.base_weight, Vec3f(0.0f), Vec3f(1.0f));
    const float ss = std::clamp(m.subsurface, 0.0f, 1.0f);
    const float metal = m_metal;  // clamp(metalness, 0, 1), or 0
    if (m_kind == BsdfKind::Leaf) {
        const float t = std::clamp(m.transmission, 0.0f, 1.0f);
        m_diffuse = base * (1.0f - t);
        m_transmit = base * t * m.transmission_color;
        if (ss > 0.0f) {  // thin-walled subsurface = diffuse transmission with subsurface_color
            m_diffuse *= 1.0f - ss;
            m_transmit = m_transmit * (1.0f - ss) + ss * m.subsurface_color;
        }
    } else {
        // Solid subsurface: no volume transport; its albedo is subsurface_color, so the diffuse
        // limit (zero radius) is a Lambertian lobe of that colour.
        m_diffuse = ss > 0.0f ? base * (1.0f - ss) + ss * m.subsurface_color : base;
        m_transmit = Vec3f(0.0f);
    }
    if (metal > 0.0f) {
        m_metal_f0 = base;  // F0 = base_weight·base_color
        const Vec3f fs_bar = base + (Vec3f(1.0f) - base) * pow5(1.0f - kMuBar);
        m_metal_b = fs_bar *
                    (Vec3f(1.0f) - glm::clamp(m.specular_color, Vec3f(0.0f), Vec3f(1.0f))) /
                    (kMuBar * pow5(1.0f - kMuBar) * (1.0f - kMuBar));
        m_diffuse *= 1.0f - metal;
        m_transmit *= 1.0f - metal;
        // Multiple scattering between the metal's microfacets (Kulla & Conty 2017):
        // f_ms = F_ms (1 - E(μo)) (1 - E(μi)) / (π (1 - Ē)), F_ms = F̄² Ē / (1 - F̄ (1 - Ē)),
        // F̄ the cosine-weighted average of the F82-tint Schlick F (F0 + (1-F0)/21 - b/126).
        const GgxAlbedoTable& t = ggx_albedo_table();
        const float e_avg = t.avg[m_ms_row] + (t.avg[m_ms_row + 1] - t.avg[m_ms_row]) * m_ms_w;
        const Vec3f f_avg = glm::clamp(
            m_metal_f0 + (Vec3f(1.0f) - m_metal_f0) * (1.0f / 21.0f) - m_metal_b * (1.0f / 126.0f),
            Vec3f(0.0f), Vec3f(1.0f));
        const Vec3f f_ms = f_avg * f_avg * e_avg / (Vec3f(1.0f) - f_avg * (1.0f - e_avg));
        m_metal_ms = f_ms * (metal * kInvPi / std::max(1.0f - e_avg, 1e-4f));
        m_metal_ms_albedo = luminance(f_ms) * metal;
    }
    if (m_rough) {
        const float avg = m_on_a * (1.0f + kFon2 * m_sigma);
        // ρ_ms = ρ² Ē / (1 - ρ(1 - Ē)), on the reflectance before the (1 - M) metal split.
        const Vec3f rho = metal < 1.0f ? m_diffuse / (1.0f - metal) : Vec3f(0.0f);
        m_ms =
            rho * rho * avg / (Vec3f(1.0f) - rho * (1.0f - avg)) * ((1.0f - metal) / (1.0f - avg));
    }
    if (m_kind == BsdfKind::Leaf) {
        const float lr = luminance(m_diffuse), lt = luminance(m_transmit);
        m_p_transmit = lr + lt > 0.0f ? lt / (lr + lt) : 0.0f;
    }
}

float Bsdf::spec_probability(float cos_o) const {
    if (!m_has_spec) return 0.0f;
    const float fd = m_spec_weight > 0.0f ? schlick(m_f0, cos_o) : 0.0f;
    float s = luminance(m_spec_color) * fd;
    const float d_base = luminance(m_diffuse + m_transmit) * (1.0f - m_spec_weight * fd);
    float d = d_base;
    if (m_metal > 0.0f) {
        const float f0 = luminance(m_metal_f0);
        s += m_metal * (f0 + (1.0f - f0) * pow5(std::clamp(1.0f - cos_o, 0.0f, 1.0f)));
        d += m_metal_ms_albedo * (1.0f - metal_albedo_ss(cos_o));  // its multiple scattering
    }
    if (!(d > 0.0f)) return s > 0.0f ? 1.0f : 0.0f;
    const float p = s / std::max(s + d, 1e-6f);
    // Clamped so neither strategy starves when both carry a real diffuse part; a pure metal's
    // cosine strategy only covers its (small, smooth) multiple-scattering lobe.
    return d_base > 0.0f ? std::clamp(p, 0.1f, 0.9f) : std::clamp(p, 0.02f, 0.98f);
}

Vec3f Bsdf::diffuse_f(const Vec3f& wo, const Vec3f& wi) const {
    if (!m_rough) return m_diffuse * kInvPi;
    const float s = glm::dot(wi, wo) - wi.z * wo.z;
    const float s_over_t = s > 0.0f ? s / std::max(wi.z, wo.z) : s;
    const float eo = eon_albedo(wo.z, m_sigma), ei = eon_albedo(wi.z, m_sigma);
    return m_diffuse * (kInvPi * m_on_a * (1.0f + m_sigma * s_over_t)) +
           m_ms * (kInvPi * std::max(1e-7f, 1.0f - eo) * std::max(1e-7f, 1.0f - ei));
}

Vec3f Bsdf::spec_f(const BsdfOutgoing& o, const Vec3f& wi) const {
    const Vec3f& wo = o.local;
    if (wi.z < 1e-7f || wo.z < 1e-7f) return Vec3f(0.0f);  // G2 → 0; avoids 0/0 at the horizon
    const Vec3f h = glm::normalize(wo + wi);
    const float a2 = m_alpha * m_alpha;
    const float cos_oh = glm::dot(wo, h);
    // Height-correlated Smith G2 = 1 / (1 + Λ(wo) + Λ(wi)) (Heitz 2014).
    const float g2 = 1.0f / (1.0f + o.lambda + smith_lambda(wi.z, a2));
    const float dg = ggx_d(h.z, a2) * g2 / (4.0f * wo.z * wi.z);
    Vec3f F = m_spec_color * schlick(m_f0, cos_oh);
    if (m_metal > 0.0f) {  // F82-tint Schlick, clamped to [0, 1]
        const float mc = std::clamp(1.0f - cos_oh, 0.0f, 1.0f);
        const Vec3f fs = m_metal_f0 + (Vec3f(1.0f) - m_metal_f0) * pow5(mc);
        F += m_metal *
             glm::clamp(fs - m_metal_b * (cos_oh * pow5(mc) * mc), Vec3f(0.0f), Vec3f(1.0f));
    }
    return F * dg;
}

BsdfOutgoing Bsdf::outgoing(const Vec3f& wo_w) const {
    BsdfOutgoing o;
    o.world = wo_w;
    o.local.z = glm::dot(wo_w, m_n);
    if ((!m_has_spec && !m_rough) || o.local.z <= 0.0f) return o;  // the queries need no more
    o.local = to_local(wo_w);
    const float cos_o = o.local.z;
    o.p_spec = spec_probability(cos_o);
    if (m_spec_weight > 0.0f) o.layer = 1.0f - m_spec_weight * schlick(m_f0, cos_o);
    if (m_has_spec) {
        const float a2 = m_alpha * m_alpha;
        o.lambda = smith_lambda(cos_o, a2);
        o.g1 = smith_g1(cos_o, a2);
    }
    if (m_metal > 0.0f) o.metal_e_ss = metal_albedo_ss(cos_o);
    return o;
}

Vec3f Bsdf::eval(const BsdfOutgoing& o, const Vec3f& wi_w) const {
    const float cos_o = o.local.z, cos_i = glm::dot(wi_w, m_n);
    if (cos_o <= 0.0f) return Vec3f(0.0f);
    if (!m_has_spec && !m_rough) {  // Lambert / plain sheet, the common case: no local frame needed
        if (cos_i < 0.0f)
            return m_kind == BsdfKind::Leaf ? m_transmit * (-cos_i * kInvPi) : Vec3f(0.0f);
        return m_diffuse * (cos_i * kInvPi);
    }
    if (cos_i < 0.0f) {
        if (m_kind != BsdfKind::Leaf) return Vec3f(0.0f);
        return m_transmit * (o.layer * -cos_i * kInvPi);
    }
    if (cos_i == 0.0f) return Vec3f(0.0f);
    return eval_local(o, to_local(wi_w));
}

Vec3f Bsdf::eval_local(const BsdfOutgoing& o, const Vec3f& wi) const {
    const float layer = o.layer;
    if (wi.z < 0.0f)
        return m_kind == BsdfKind::Leaf ? m_transmit * (layer * -wi.z * kInvPi) : Vec3f(0.0f);
    if (wi.z == 0.0f) return Vec3f(0.0f);
    Vec3f f = diffuse_f(o.local, wi) * layer;
    if (m_has_spec) f += spec_f(o, wi);
    if (m_metal > 0.0f) f += m_metal_ms * ((1.0f - o.metal_e_ss) * (1.0f - metal_albedo_ss(wi.z)));
    return f * wi.z;
}

float Bsdf::pdf(const BsdfOutgoing& o, const Vec3f& wi_w) const {
    const float cos_o = o.local.z, cos_i = glm::dot(wi_w, m_n);
    if (cos_o <= 0.0f) return 0.0f;
    const float p_spec = o.p_spec;
    if (cos_i < 0.0f)
        return m_kind == BsdfKind::Leaf ? (1.0f - p_spec) * m_p_transmit * -cos_i * kInvPi : 0.0f;
    if (cos_i == 0.0f) return 0.0f;
    return pdf_reflect(o, cos_i, glm::dot(glm::normalize(o.world + wi_w), m_n));
}

float Bsdf::pdf_reflect(const BsdfOutgoing& o, float cos_i, float cos_h) const {
    const float p_spec = o.p_spec;
    float p = (1.0f - p_spec) * (1.0f - m_p_transmit) * cos_i * kInvPi;
    if (p_spec > 0.0f) {
        // Visible normals: pdf(wi) = D_wo(h) / (4 wo·h) = G1(wo) D(h) / (4 cosθo)
        const float a2 = m_alpha * m_alpha;
        p += p_spec * o.g1 * ggx_d(cos_h, a2) / (4.0f * o.local.z);
    }
    return p;
}

bool Bsdf::sample(const BsdfOutgoing& o, float u0, Vec2f u, BsdfSample& out) const {
    // Lambert / plain sheet: weight = ρ/(lobe probability), no eval/pdf.
    if (!m_has_spec && !m_rough) {
        if (!(o.local.z > 0.0f)) return false;
        Vec3f wi = cosine_hemisphere(u);
        if (wi.z == 0.0f) return false;
        float p_lobe = 1.0f - m_p_transmit;
        Vec3f rho = m_diffuse;
        if (m_kind == BsdfKind::Leaf && u0 < m_p_transmit) {
            wi.z = -wi.z;
            p_lobe = m_p_transmit;
            rho = m_transmit;
        }
        if (!(p_lobe > 0.0f)) return false;
        out.wi = to_world(wi);
        out.pdf = p_lobe * std::fabs(wi.z) * kInvPi;
        out.weight = rho / p_lobe;
        return true;
    }
    const Vec3f& wo = o.local;
    if (wo.z <= 0.0f) return false;
    Vec3f wi;
    const float p_spec = o.p_spec;
    if (u0 < p_spec) {
        const Vec3f h = sample_vndf(wo, m_alpha, u);
        wi = 2.0f * glm::dot(wo, h) * h - wo;
        if (wi.z <= 0.0f) return false;
    } else {
        wi = cosine_hemisphere(u);
        if (m_kind == BsdfKind::Leaf) {
            const float u_t = p_spec > 0.0f ? (u0 - p_spec) / (1.0f - p_spec) : u0;
            if (u_t < m_p_transmit) wi.z = -wi.z;
        }
    }
    if (wi.z == 0.0f) return false;
    // pdf and f from the local directions, with the lobe probability already at hand.
    out.pdf = wi.z < 0.0f ? (1.0f - p_spec) * m_p_transmit * -wi.z * kInvPi
                          : pdf_reflect(o, wi.z, glm::normalize(wo + wi).z);
    if (!(out.pdf > 0.0f)) return false;
    out.wi = to_world(wi);
    out.weight = eval_local(o, wi) / out.pdf;
    return true;
}

}  // namespace iamatree::render
