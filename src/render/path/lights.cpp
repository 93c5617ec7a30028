#include "render/path/lights.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "image/image_reader.h"
#include "render/path/fast_trig.h"
#include "render/path/shading_math.h"

namespace iamatree::render {
namespace {

Vec3f finite_nonneg(const Vec3& v, const char* what) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(v[i]) || v[i] < 0.0)
            throw_input_error(SourceLoc{}, std::string(what) + " must be finite and >= 0");
    return Vec3f(v);
}
}  // namespace

Sun::Sun(const scene::Sun& desc) {
    m_enabled = desc.enabled;
    if (!m_enabled) return;
    const double len = glm::length(desc.direction);
    if (!(len > 0.0)) throw_input_error(SourceLoc{}, "sun.direction must be a non-zero vector");
    if (!(desc.angular_diameter_deg > 0.0 && desc.angular_diameter_deg < 90.0))
        throw_input_error(SourceLoc{},
                          "sun.angular_diameter_deg out of range (expected 0 < d < 90)");
    m_direction = Vec3f(desc.direction / len);
    orthonormal_basis(m_direction, m_tangent, m_bitangent);
    const double half = glm::radians(desc.angular_diameter_deg) * 0.5;
    m_cos_max = static_cast<float>(std::cos(half));
    m_pdf = static_cast<float>(1.0 / (2.0 * kPi * (1.0 - std::cos(half))));
    const double sin2 = std::sin(half) * std::sin(half);
    m_radiance = finite_nonneg(desc.irradiance, "sun.irradiance") / static_cast<float>(kPi * sin2);
}

LightSample Sun::sample(Vec2f u) const {
    LightSample s;
    if (!m_enabled) return s;
    const float cos_t = 1.0f - u.x * (1.0f - m_cos_max);
    const float sin_t = std::sqrt(std::max(0.0f, 1.0f - cos_t * cos_t));
    float sin_p, cos_p;
    sincos_turns(u.y, sin_p, cos_p);
    // Unit to float precision already (orthonormal frame, cos² + sin² = 1): no normalize.
    s.wi = m_direction * cos_t + (m_tangent * cos_p + m_bitangent * sin_p) * sin_t;
    s.radiance = m_radiance;
    s.pdf = m_pdf;
    return s;
}

Distribution2D::Distribution2D(const std::vector<float>& weights, int nu, int nv)
    : m_nu(nu), m_nv(nv), m_cell(weights) {
    const std::size_t n = weights.size();
    double total = 0.0;
    for (float w : weights) total += w;
    m_total = static_cast<float>(total);
    m_threshold.assign(n, 1.0f);
    m_alias.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_alias[i] = static_cast<std::uint32_t>(i);
    if (!(total > 0.0)) return;
    // Vose's alias method: scaled weights p_i = w_i n / total; pair each small with a large.
    std::vector<double> p(n);
    std::vector<std::uint32_t> small, large;
    for (std::size_t i = 0; i < n; ++i) {
        p[i] = static_cast<double>(weights[i]) * static_cast<double>(n) / total;
        (p[i] < 1.0 ? small : large).push_back(static_cast<std::uint32_t>(i));
    }
    while (!small.empty() && !large.empty()) {
        const std::uint32_t s = small.back(), l = large.back();
        small.pop_back();
        m_threshold[s] = static_cast<float>(p[s]);
        m_alias[s] = l;
        p[l] -= 1.0 - p[s];
        if (p[l] < 1.0) {
            large.pop_back();
            small.push_back(l);
        }
    }
}

Vec2f Distribution2D::sample(Vec2f rnd, float& pdf) const {
    // rnd.x picks the table slot and (its fraction) the alias coin; rnd.y places the point
    // inside the cell, split into two uniform coordinates.
    const std::size_t n = m_cell.size();
    const float x = rnd.x * static_cast<float>(n);
    std::size_t i = std::min(static_cast<std::size_t>(x), n - 1);
    const float coin = x - static_cast<float>(i);
    if (coin >= m_threshold[i]) i = m_alias[i];
    const float w = m_cell[i];
    pdf = w * static_cast<float>(n) / m_total;
    const int u = static_cast<int>(i % static_cast<std::size_t>(m_nu));
    const int v = static_cast<int>(i / static_cast<std::size_t>(m_nu));
    const float y = rnd.y * 4096.0f;
    const float fu = std::floor(y) / 4096.0f, fv = y - std::floor(y);
    return {(static_cast<float>(u) + fu) / static_cast<float>(m_nu),
            (static_cast<float>(v) + fv) / static_cast<float>(m_nv)};
}

float Distribution2D::pdf(Vec2f uv) const {
    if (m_total <= 0.0f) return 0.0f;
    const int u = std::clamp(static_cast<int>(uv.x * static_cast<float>(m_nu)), 0, m_nu - 1);
    const int v = std::clamp(static_cast<int>(uv.y * static_cast<float>(m_nv)), 0, m_nv - 1);
    return m_cell[static_cast<std::size_t>(v) * m_nu + u] * static_cast<float>(m_nu) *
           static_cast<float>(m_nv) / m_total;
}

Sky::Sky(const scene::Sky& desc, bool ground_below) {
    if (!std::isfinite(desc.intensity) || desc.intensity < 0.0)
        throw_input_error(SourceLoc{}, "sky.intensity must be finite and >= 0");
    const float k = static_cast<float>(desc.intensity);
    m_rotation = static_cast<float>(glm::radians(desc.rotation_deg));
    if (desc.type == scene::SkyType::Constant || desc.type == scene::SkyType::None) {
        m_kind = Kind::Constant;
        m_constant = desc.type == scene::SkyType::None
                         ? Vec3f(0.0f)
                         : finite_nonneg(desc.constant, "sky.constant") * k;
    } else if (desc.type == scene::SkyType::Gradient) {
        m_kind = Kind::Gradient;
        m_zenith = finite_nonneg(desc.zenith, "sky.zenith") * k;
        m_horizon = finite_nonneg(desc.horizon, "sky.horizon") * k;
        m_ground = finite_nonneg(desc.ground, "sky.ground") * k;
    } else {
        m_kind = Kind::Environment;
        const image::FloatImage img = image::read_float_image(desc.environment);
        m_width = img.width;
        m_height = img.height;
        m_pixels.resize(static_cast<std::size_t>(m_width) * m_height);
        for (int y = 0; y < m_height; ++y)
            for (int x = 0; x < m_width; ++x) {
                Vec3f c;
                for (int ch = 0; ch < 3; ++ch) {
                    float v = img.at(x, y, std::min(ch, img.channels - 1));
                    c[ch] = std::isfinite(v) && v > 0.0f ? v * k : 0.0f;
                }
                m_pixels[static_cast<std::size_t>(y) * m_width + x] = c;
            }
    }
    // Sampling grid: weight = luminance × sinθ of each cell (equal-area correction).
    const int nu = m_kind == Kind::Environment ? m_width : 64;
    const int nv = m_kind == Kind::Environment ? m_height : 32;
    std::vector<float> weights(static_cast<std::size_t>(nu) * nv);
    for (int v = 0; v < nv; ++v) {
        const float theta = (static_cast<float>(v) + 0.5f) / static_cast<float>(nv) * kPiF;
        for (int u = 0; u < nu; ++u) {
            const Vec2f uv((static_cast<float>(u) + 0.5f) / static_cast<float>(nu),
                           (static_cast<float>(v) + 0.5f) / static_cast<float>(nv));
            const Vec3f L = m_kind == Kind::Environment
                                ? m_pixels[static_cast<std::size_t>(v) * nu + u]
                                : radiance(uv_to_direction(uv));
            weights[static_cast<std::size_t>(v) * nu + u] = luminance(L) * std::sin(theta);
        }
    }
    // Cells of a gradient sky straddling the horizon are tabulated at their centre only, so give
    // every cell a floor (1% of the mean) to keep pdf > 0 wherever radiance may be > 0.
    double sum = 0.0;
    for (float w : weights) sum += w;
    if (sum > 0.0) {
        const float floor_w = static_cast<float>(0.01 * sum / static_cast<double>(weights.size()));
        for (int v = 0; v < nv; ++v) {
            const float s =
                std::sin((static_cast<float>(v) + 0.5f) / static_cast<float>(nv) * kPiF);
            const bool below = static_cast<float>(v) / static_cast<float>(nv) >=
                               0.5f;  // whole cell under the horizon
            for (int u = 0; u < nu; ++u) {
                float& w = weights[static_cast<std::size_t>(v) * nu + u];
                w = ground_below && below ? 0.0f : w + floor_w * s;
            }
        }
        m_distribution = Distribution2D(weights, nu, nv);
    }
}

// Equirectangular: u = φ / 2π with φ = atan2(y, x) - rotation, v = θ / π with θ from +Z (row 0
// is the zenith).
Vec2f Sky::direction_to_uv(const Vec3f& w) const {
    float phi = std::atan2(w.y, w.x) - m_rotation;
    phi -= 2.0f * kPiF * std::floor(phi / (2.0f * kPiF));
    const float theta = std::acos(std::clamp(w.z, -1.0f, 1.0f));
    return {phi / (2.0f * kPiF), theta / kPiF};
}

Vec3f Sky::uv_to_direction(Vec2f uv) const {
    float sin_p, cos_p, sin_t, cos_t;
    sincos_turns(uv.x + m_rotation * (0.5f / kPiF), sin_p, cos_p);
    sincos_turns(0.5f * uv.y, sin_t, cos_t);  // θ = π v
    return {sin_t * cos_p, sin_t * sin_p, cos_t};
}

Vec3f Sky::radiance(const Vec3f& w) const {
    switch (m_kind) {
        case Kind::Constant:
            return m_constant;
        case Kind::Gradient:  // L = horizon + (zenith - horizon)·sin(elevation); ground below
            return w.z < 0.0f ? m_ground : m_horizon + (m_zenith - m_horizon) * w.z;
        case Kind::Environment: {
            // Bilinear between texel centres: wraps around in φ, clamps at the poles.
            const Vec2f uv = direction_to_uv(w);
            const float fx = uv.x * static_cast<float>(m_width) - 0.5f,
                        fy = uv.y * static_cast<float>(m_height) - 0.5f;
            const float x0f = std::floor(fx), y0f = std::floor(fy);
            const float tx = fx - x0f, ty = fy - y0f;
            const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
            auto texel = [&](int x, int y) -> const Vec3f& {
                x = ((x % m_width) + m_width) % m_width;
                y = std::clamp(y, 0, m_height - 1);
                return m_pixels[static_cast<std::size_t>(y) * m_width + x];
            };
            return (texel(x0, y0) * (1.0f - tx) + texel(x0 + 1, y0) * tx) * (1.0f - ty) +
                   (texel(x0, y0 + 1) * (1.0f - tx) + texel(x0 + 1, y0 + 1) * tx) * ty;
        }
    }
    return Vec3f(0.0f);
}

LightSample Sky::sample(Vec2f u) const {
    LightSample s;
    if (!m_distribution.valid()) return s;
    float pdf_uv = 0.0f;
    const Vec2f uv = m_distribution.sample(u, pdf_uv);
    float sin_t, cos_t;
    sincos_turns(0.5f * uv.y, sin_t, cos_t);  // θ = π v
    if (pdf_uv <= 0.0f || sin_t <= 0.0f) return s;
    s.wi = uv_to_direction(uv);
    // dω = 2π² sinθ du dv, so pdf_ω = pdf_uv / (2π² sinθ). Evaluated through pdf(wi), the same
    // path MIS uses for BSDF-sampled rays, so both strategies always agree on the density
    // (they could differ by a cell at float-rounded cell borders and near the poles).
    s.pdf = pdf(s.wi);
    s.radiance = radiance(s.wi);
    return s;
}

float Sky::pdf(const Vec3f& w) const {
    if (!m_distribution.valid()) return 0.0f;
    const Vec2f uv = direction_to_uv(w);
    float sin_t, cos_t;
    sincos_turns(0.5f * uv.y, sin_t, cos_t);  // θ = π v
    if (sin_t <= 0.0f) return 0.0f;
    return m_distribution.pdf(uv) / (2.0f * kPiF * kPiF * sin_t);
}

}  // namespace iamatree::render
