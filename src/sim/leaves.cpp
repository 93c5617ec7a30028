#include "sim/leaves.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace iamatree::sim {

LeafSystem::LeafSystem(const LeafParams& params, std::uint64_t seed, int tree_index)
    : m_params(params), m_seed(seed), m_tree(tree_index) {
    m_leaves.reserve(1024);
}

void LeafSystem::advance(double dt) {
    for (LeafState& l : m_leaves) {
        l.position += l.velocity * dt;  // x(t+dt) = x(t) + v dt, v constant
        l.age_s += dt;
        const double a = std::min(l.age_s / l.lifetime_s, 1.0);
        l.size = m_params.size * (1.0 - kLeafShrink * a);
    }
    const double ground = m_params.ground_z;
    m_leaves.erase(std::remove_if(m_leaves.begin(), m_leaves.end(),
                                  [ground](const LeafState& l) {
                                      return l.position.z <= ground || l.age_s >= l.lifetime_s;
                                  }),
                   m_leaves.end());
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
    l.lifetime_s = std::clamp(life, 1e-3, kMaxLeafLifetimeS);
    l.size = m_params.size;
    l.hue_control = c.leaf_hue;
    l.value_control = c.leaf_value;
    return l;
}

void LeafSystem::emit(double dt, const mapping::ControlSample& c, double unit,
                      const std::array<Vec3, kBranchCount>& tips_world) {
    const double rate = std::max(0.0, m_params.rate_max * c.leaf_rate);  // particles/s per emitter
    for (int e = 0; e < kBranchCount; ++e) {
        const auto ei = static_cast<std::size_t>(e);
        m_accumulator[ei] += rate * dt;  // fractional accumulation
        while (m_accumulator[ei] >= 1.0) {
            m_accumulator[ei] -= 1.0;
            m_leaves.push_back(make_leaf(e, m_count[ei]++, tips_world[ei], c, unit));
        }
    }
    m_peak = std::max(m_peak, m_leaves.size());
}

}  // namespace iamatree::sim
