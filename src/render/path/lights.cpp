#include "render/path/lights.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "image/image_reader.h"

namespace iamatree::render {
namespace {
constexpr float kPiF = static_cast<float>(kPi);

float luminance(const Vec3f& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

void orthonormal_basis(const Vec3f& n, Vec3f& t, Vec3f& b) {  // Duff et al. 2017
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float bb = n.x * n.y * a;
    t = Vec3f(1.0f + sign * n.x * n.x * a, sign * bb, -sign * n.x);
    b = Vec3f(bb, sign + n.y * n.y * a, -n.y);
}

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
        throw_input_error(SourceLoc{}, "sun.angular_diameter_deg out of range (expected 0 < d < 90)");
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
    const float phi = 2.0f * kPiF * u.y;
    s.wi = glm::normalize(m_direction * cos_t + (m_tangent * std::cos(phi) + m_bitangent * std::sin(phi)) * sin_t);
    s.radiance = m_radiance;
    s.pdf = m_pdf;
    return s;
}

Distribution2D::Distribution2D(const std::vector<float>& weights, int nu, int nv)
    : m_nu(nu), m_nv(nv), m_cell(weights) {
    m_conditional_cdf.assign(static_cast<std::size_t>(nv) * (nu + 1), 0.0f);
    m_row_weight.assign(nv, 0.0f);
    m_marginal_cdf.assign(nv + 1, 0.0f);
    double total = 0.0;
    for (int v = 0; v < nv; ++v) {
        float* cdf = &m_conditional_cdf[static_cast<std::size_t>(v) * (nu + 1)];
        double acc = 0.0;
        for (int u = 0; u < nu; ++u) {
            acc += weights[static_cast<std::size_t>(v) * nu + u];
            cdf[u + 1] = static_cast<float>(acc);
        }
        m_row_weight[v] = static_cast<float>(acc);
        total += acc;
        m_marginal_cdf[v + 1] = static_cast<float>(total);
    }
    m_total = static_cast<float>(total);
}

Vec2f Distribution2D::sample(Vec2f rnd, float& pdf) const {
    // Row by the marginal CDF, then column by that row's conditional CDF; linear inside a cell.
    const float tv = rnd.y * m_total;
    int v = static_cast<int>(std::upper_bound(m_marginal_cdf.begin() + 1, m_marginal_cdf.end(), tv) -
                             (m_marginal_cdf.begin() + 1));
    v = std::clamp(v, 0, m_nv - 1);
    while (v < m_nv - 1 && m_row_weight[v] <= 0.0f) ++v;
    const float* cdf = &m_conditional_cdf[static_cast<std::size_t>(v) * (m_nu + 1)];
    const float tu = rnd.x * m_row_weight[v];
    int u = static_cast<int>(std::upper_bound(cdf + 1, cdf + m_nu + 1, tu) - (cdf + 1));
    u = std::clamp(u, 0, m_nu - 1);
    while (u < m_nu - 1 && m_cell[static_cast<std::size_t>(v) * m_nu + u] <= 0.0f) ++u;
    const float w = m_cell[static_cast<std::size_t>(v) * m_nu + u];
    const float fu = w > 0.0f ? std::clamp((tu - cdf[u]) / w, 0.0f, 0.99999994f) : 0.5f;
    const float rv = m_row_weight[v] > 0.0f
                         ? std::clamp((tv - m_marginal_cdf[v]) / m_row_weight[v], 0.0f, 0.99999994f)
                         : 0.5f;
    pdf = w * static_cast<float>(m_nu) * static_cast<float>(m_nv) / m_total;
    return {(static_cast<float>(u) + fu) / static_cast<float>(m_nu),
            (static_cast<float>(v) + rv) / static_cast<float>(m_nv)};
}

float Distribution2D::pdf(Vec2f uv) const {
    if (m_total <= 0.0f) return 0.0f;
    const int u = std::clamp(static_cast<int>(uv.x * static_cast<float>(m_nu)), 0, m_nu - 1);
    const int v = std::clamp(static_cast<int>(uv.y * static_cast<float>(m_nv)), 0, m_nv - 1);
    return m_cell[static_cast<std::size_t>(v) * m_nu + u] * static_cast<float>(m_nu) *
           static_cast<float>(m_nv) / m_total;
}

Sky::Sky(const scene::Sky& desc) {
    if (!std::isfinite(desc.intensity) || desc.intensity < 0.0)
        throw_input_error(SourceLoc{}, "sky.intensity must be finite and >= 0");
    const float k = static_cast<float>(desc.intensity);
    m_rotation = static_cast<float>(glm::radians(desc.rotation_deg));
    if (desc.type == "constant") {
        m_kind = Kind::Constant;
        m_constant = finite_nonneg(desc.constant, "sky.constant") * k;
    } else if (desc.type == "gradient") {
        m_kind = Kind::Gradient;
        m_zenith = finite_nonneg(desc.zenith, "sky.zenith") * k;
        m_horizon = finite_nonneg(desc.horizon, "sky.horizon") * k;
        m_ground = finite_nonneg(desc.ground, "sky.ground") * k;
    } else if (desc.type == "environment") {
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
    } else {
        throw_input_error(SourceLoc{}, "unknown sky.type '" + desc.type +
                                           "' (expected constant, gradient or environment)");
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
            const Vec3f L = m_kind == Kind::Environment ? m_pixels[static_cast<std::size_t>(v) * nu + u]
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
            const float s = std::sin((static_cast<float>(v) + 0.5f) / static_cast<float>(nv) * kPiF);
            for (int u = 0; u < nu; ++u) weights[static_cast<std::size_t>(v) * nu + u] += floor_w * s;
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
    const float phi = uv.x * 2.0f * kPiF + m_rotation;
    const float theta = uv.y * kPiF;
    const float st = std::sin(theta);
    return {st * std::cos(phi), st * std::sin(phi), std::cos(theta)};
}

Vec3f Sky::radiance(const Vec3f& w) const {
    switch (m_kind) {
        case Kind::Constant:
            return m_constant;
        case Kind::Gradient:  // L = horizon + (zenith - horizon)·sin(elevation); ground below
            return w.z < 0.0f ? m_ground : m_horizon + (m_zenith - m_horizon) * w.z;
        case Kind::Environment: {
            const Vec2f uv = direction_to_uv(w);
            const int x = std::clamp(static_cast<int>(uv.x * static_cast<float>(m_width)), 0, m_width - 1);
            const int y = std::clamp(static_cast<int>(uv.y * static_cast<float>(m_height)), 0, m_height - 1);
            return m_pixels[static_cast<std::size_t>(y) * m_width + x];
        }
    }
    return Vec3f(0.0f);
}

LightSample Sky::sample(Vec2f u) const {
    LightSample s;
    if (!m_distribution.valid()) return s;
    float pdf_uv = 0.0f;
    const Vec2f uv = m_distribution.sample(u, pdf_uv);
    const float sin_t = std::sin(uv.y * kPiF);
    if (pdf_uv <= 0.0f || sin_t <= 0.0f) return s;
    s.wi = uv_to_direction(uv);
    s.pdf = pdf_uv / (2.0f * kPiF * kPiF * sin_t);  // dω = 2π² sinθ du dv
    s.radiance = radiance(s.wi);
    return s;
}

float Sky::pdf(const Vec3f& w) const {
    if (!m_distribution.valid()) return 0.0f;
    const Vec2f uv = direction_to_uv(w);
    const float sin_t = std::sin(uv.y * kPiF);
    if (sin_t <= 0.0f) return 0.0f;
    return m_distribution.pdf(uv) / (2.0f * kPiF * kPiF * sin_t);
}

}  // namespace iamatree::render
