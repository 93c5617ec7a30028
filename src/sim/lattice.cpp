#include "sim/lattice.h"

#include <cmath>

#include "sim/rk4.h"

namespace iamatree::sim {

std::string particle_name(int p) {
    if (p == kApex) return "apex";
    if (p == kCentre) return "centre";
    return "tip" + std::to_string(p - kTip0);
}

std::string spring_name(int s) {
    const SpringDef& d = kSprings.at(static_cast<std::size_t>(s));
    return particle_name(d.a) + "-" + particle_name(d.b);
}

Lattice::Lattice(const std::array<Vec3, kBranchCount>& tips_rest)
    : m_x(tips_rest), m_x0(tips_rest) {
    // Centre of mass of the tree: centroid of the apex (origin) and the three tips.
    m_centre_rest = (tips_rest[0] + tips_rest[1] + tips_rest[2]) * 0.25;
    for (int s = 0; s < kSpringCount; ++s)
        m_rest[static_cast<std::size_t>(s)] = spring_length(s, m_centre_rest);
}

std::array<Vec3, kParticleCount> Lattice::particles(const Vec3& centre) const {
    return {Vec3(0.0), m_x[0], m_x[1], m_x[2], centre};
}

double Lattice::spring_length(int spring, const Vec3& centre) const {
    const auto p = particles(centre);
    const SpringDef& d = kSprings[static_cast<std::size_t>(spring)];
    return glm::length(p[static_cast<std::size_t>(d.b)] - p[static_cast<std::size_t>(d.a)]);
}

void Lattice::accelerations(const std::array<Vec3, kBranchCount>& x,
                            const std::array<Vec3, kBranchCount>& v, const StageInputs& in,
                            std::array<Vec3, kBranchCount>& acc) const {
    // Positions/velocities of all particles: apex fixed at the origin, centre kinematic.
    const std::array<Vec3, kParticleCount> px = {Vec3(0.0), x[0], x[1], x[2], in.centre};
    const std::array<Vec3, kParticleCount> pv = {Vec3(0.0), v[0], v[1], v[2], in.centre_velocity};
    std::array<Vec3, kParticleCount> force{};
    for (int s = 0; s < kSpringCount; ++s) {
        const auto a = static_cast<std::size_t>(kSprings[static_cast<std::size_t>(s)].a);
        const auto b = static_cast<std::size_t>(kSprings[static_cast<std::size_t>(s)].b);
        const Vec3 d = px[b] - px[a];
        const double len = glm::length(d);
        if (len <= 0.0) continue;  // coincident particles: no defined direction
        const Vec3 u = d / len;
        const double rest = m_rest[static_cast<std::size_t>(s)] * in.rest_scale;
        // Linear damped spring: f = (ks (|d| - L) + kd (v_b - v_a)·u) u, pulling a towards b.
        const Vec3 f = u * (in.ks * (len - rest) + in.kd * glm::dot(pv[b] - pv[a], u));
        force[a] += f;
        force[b] -= f;
    }
    const double kb = kAnchor * in.ks, kbd = kAnchor * in.kd;
    for (int i = 0; i < kBranchCount; ++i) {
        const auto t = static_cast<std::size_t>(i);
        // Branch elasticity towards the (breathing-scaled) rest position: -kb (x - s x0) - kbd v.
        const Vec3 anchor = -(x[t] - m_x0[t] * in.rest_scale) * kb - v[t] * kbd;
        acc[t] = (force[static_cast<std::size_t>(kTip0 + i)] + anchor) / kTipMassKg;
    }
}

void Lattice::step_rk4(double dt, const StageInputs& in0, const StageInputs& in_half,
                       const StageInputs& in1) {
    // State y = (x_tip0..2, v_tip0..2) flattened: 18 doubles.
    std::array<double, 18> y;
    for (int i = 0; i < kBranchCount; ++i)
        for (int c = 0; c < 3; ++c) {
            y[static_cast<std::size_t>(3 * i + c)] = m_x[static_cast<std::size_t>(i)][c];
            y[static_cast<std::size_t>(9 + 3 * i + c)] = m_v[static_cast<std::size_t>(i)][c];
        }
    const StageInputs* inputs[4] = {&in0, &in_half, &in_half, &in1};
    rk4_step(y, dt, [&](int stage, const std::array<double, 18>& s, std::array<double, 18>& dydt) {
        std::array<Vec3, kBranchCount> x, v, a;
        for (std::size_t i = 0; i < 3; ++i) {
            x[i] = Vec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]);
            v[i] = Vec3(s[9 + 3 * i], s[9 + 3 * i + 1], s[9 + 3 * i + 2]);
        }
        accelerations(x, v, *inputs[stage], a);
        for (std::size_t i = 0; i < 3; ++i)
            for (int c = 0; c < 3; ++c) {
                dydt[3 * i + static_cast<std::size_t>(c)] = v[i][c];      // x' = v
                dydt[9 + 3 * i + static_cast<std::size_t>(c)] = a[i][c];  // v' = F / m
            }
    });
    for (int i = 0; i < kBranchCount; ++i)
        for (int c = 0; c < 3; ++c) {
            m_x[static_cast<std::size_t>(i)][c] = y[static_cast<std::size_t>(3 * i + c)];
            m_v[static_cast<std::size_t>(i)][c] = y[static_cast<std::size_t>(9 + 3 * i + c)];
        }
}

double rk4_single_spring(double m, double k, double c, double x0, double v0, double dt, int steps) {
    // x'' = -(k x + c x') / m, with the same rk4_step as the lattice.
    std::array<double, 2> y = {x0, v0};
    for (int s = 0; s < steps; ++s)
        rk4_step(y, dt, [&](int, const std::array<double, 2>& q, std::array<double, 2>& d) {
            d[0] = q[1];
            d[1] = -(k * q[0] + c * q[1]) / m;
        });
    return y[0];
}

}  // namespace iamatree::sim
