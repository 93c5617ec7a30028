#include "sim/leaves.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace iamatree::sim {

LeafSystem::LeafSystem(const LeafParams& params, std::uint64_t seed, int tree_index, double dt)
    : m_params(params), m_dt(dt), m_seed(seed), m_tree(tree_index) {
    m_particles.reserve(1024);
    m_deaths.assign(static_cast<std::size_t>(std::ceil(kMaxLeafLifetimeS / dt)) + 2, 0u);
}

LeafState LeafSystem::make_leaf(int emitter, std::uint64_t index, const Vec3& tip,
                                const mapping::ControlSample& c, double unit) const {
    Rng rng = Rng::for_key(m_seed, RngPurpose::LeafBirth, static_cast<std::uint64_t>(m_tree),
                           static_cast<std::uint64_t>(emitter), index);
    // Uniform point in the unit ball by rejection (bounded; the fallback is the centre).
    Vec3 u(0.0);
    for (int attempt = 0; attempt < 32; ++attempt) {
        const Vec3 q(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        if (glm::dot(q, q) <= 1.0) {
            u = q;
            break;
        }
    }
    const double sx = rng.uniform(-1.0, 1.0), sy = rng.uniform(-1.0, 1.0);
    LeafState l;
    l.id = leaf_id(m_tree, emitter, index);
    l.emitter = emitter;
    l.position = tip + u * m_params.birth_radius;
    // Paper: unit velocity (0, 0, -1); v.z <- -Time Effort, v.x, v.y in [-0.01, 0.01] <- Space.
    l.velocity = Vec3(sx * c.leaf_spread, sy * c.leaf_spread, c.leaf_vz) * unit;
    l.age_s = 0.0;
    double life = m_params.lifetime_s;
    if (life <= 0.0) {
        const double height = l.position.z - m_params.ground_z;
        life = l.velocity.z < 0.0 ? height / -l.velocity.z : kMaxLeafLifetimeS;
    }
    l.lifetime_s = std::clamp(life, m_dt, kMaxLeafLifetimeS);
    l.size = m_params.size;
    l.hue_control = c.leaf_hue;
    l.value_control = c.leaf_value;
    return l;
}

std::int64_t LeafSystem::steps_to_live(const LeafState& b) const {
    // First n >= 1 with n dt >= lifetime, or with z0 + v.z n dt <= ground.
    auto n_life = static_cast<std::int64_t>(std::ceil(b.lifetime_s / m_dt - 1e-9));
    if (b.velocity.z < 0.0) {
        const double n = (m_params.ground_z - b.position.z) / (b.velocity.z * m_dt);
        n_life = std::min(n_life, static_cast<std::int64_t>(std::ceil(std::max(n, 0.0))));
    }
    return std::clamp<std::int64_t>(n_life, 1, static_cast<std::int64_t>(m_deaths.size()) - 1);
}

LeafState leaf_at(const LeafBirth& b, std::int64_t step, double dt) {
    LeafState l = b.born;
    const double age = static_cast<double>(step - b.birth_step) * dt;
    l.age_s = age;
    l.position = b.born.position + b.born.velocity * age;  // x0 + v t: x += v dt, exactly
    // "The older the smaller": linear from size0 to (1 - kLeafShrink) size0 over the lifetime.
    l.size = b.born.size * (1.0 - kLeafShrink * std::min(age / l.lifetime_s, 1.0));
    return l;
}

void LeafSystem::emit(std::int64_t step, const mapping::ControlSample& c, double unit,
                      const std::array<Vec3, kBranchCount>& tips_world) {
    const std::size_t ring = m_deaths.size();
    auto slot = [ring](std::int64_t s) {
        return static_cast<std::size_t>(s % static_cast<std::int64_t>(ring));
    };
    // Leaves whose death step is `step` are gone now.
    m_live -= m_deaths[slot(step)];
    m_deaths[slot(step)] = 0;
    const double rate = std::max(0.0, m_params.rate_max * c.leaf_rate);  // particles/s per emitter
    for (int e = 0; e < kBranchCount; ++e) {
        const auto ei = static_cast<std::size_t>(e);
        m_accumulator[ei] += rate * m_dt;  // fractional accumulation
        while (m_accumulator[ei] >= 1.0) {
            m_accumulator[ei] -= 1.0;
            Particle p;
            p.born = make_leaf(e, m_count[ei]++, tips_world[ei], c, unit);
            p.birth_step = step;
            p.death_step = step + steps_to_live(p.born);
            ++m_deaths[slot(p.death_step)];
            ++m_live;
            m_particles.push_back(p);
        }
    }
    m_peak = std::max(m_peak, m_live);
    // Amortised compaction of the dead (order kept); births not yet taken stay, dead or not.
    if (step % 64 == 0) {
        std::size_t kept = 0, kept_taken = 0;
        for (std::size_t i = 0; i < m_particles.size(); ++i) {
            if (i < m_untaken && m_particles[i].death_step <= step) continue;
            if (i < m_untaken) ++kept_taken;
            m_particles[kept++] = m_particles[i];
        }
        m_particles.resize(kept);
        m_untaken = kept_taken;
    }
}

std::vector<LeafState> LeafSystem::snapshot(std::int64_t step) const {
    std::vector<LeafState> out;
    out.reserve(m_live);
    for (const Particle& p : m_particles) {
        if (p.death_step <= step || p.birth_step > step) continue;
        out.push_back(leaf_at(p, step, m_dt));
    }
    return out;
}

std::vector<LeafBirth> LeafSystem::take_births() {
    std::vector<LeafBirth> out(m_particles.begin() + static_cast<std::ptrdiff_t>(m_untaken),
                               m_particles.end());
    m_untaken = m_particles.size();
    return out;
}

}  // namespace iamatree::sim
