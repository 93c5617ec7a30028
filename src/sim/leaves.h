#pragma once
// Leaf particles (paper: "a particle emitter is attached to each end of each branch ... random
// position ... velocity constant once emitted ... x(t+dt) = x(t) + v dt").
//   rate   = rate_max * leaf_rate control (Time Effort T=1), fractional particles accumulated
//   v      = unit * (U(-1,1) spread, U(-1,1) spread, leaf_vz)   fixed at birth
//            (spread from Space Effort T=10, leaf_vz from Time Effort T=10; unit in m/s)
//   x0     = tip + birth_radius * (uniform point in the unit ball)
//   x(n)   = x0 + v (n dt) after n steps: the closed form of x += v dt for a constant v (no
//            per-step work, no accumulated rounding)
//   size   = size0 * (1 - 0.5 age / lifetime)   ("the older the smaller")
//   death  : at the first step n >= 1 with z(n) <= ground or n dt >= lifetime, where lifetime =
//            leaves.lifetime_s, or when 0 the time to reach the ground (capped at 60 s)
// Each leaf's draws come from Rng::for_key(seed, LeafBirth, tree, emitter, index): results never
// depend on threads or on other leaves.
#include <array>
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "mapping/controls.h"
#include "sim/frame_state.h"

namespace iamatree::sim {

struct LeafParams {
    double rate_max = 200.0;     // particles/s per emitter at leaf_rate = 1
    double birth_radius = 0.05;  // [m]
    double size = 0.06;          // [m] at birth
    double lifetime_s = 0.0;     // 0 = until the ground
    double ground_z = 0.0;       // world z of the ground under the tree
};

inline constexpr double kMaxLeafLifetimeS = 60.0;

// A leaf once emitted needs nothing but its birth: it moves at constant velocity, so its state
// at any later step is a closed form of this record. The cache stores births once (docs/CACHE.md
// v3) and every reader rebuilds a frame's leaves with leaf_at, the function the simulation uses.
struct LeafBirth {
    LeafState born;  // at birth: age 0, position x0, size0, colour controls (albedo by pipeline/)
    std::int64_t birth_step = 0;  // alive at the steps [birth_step, death_step)
    std::int64_t death_step = 0;  // first step past the lifetime or at/under the ground
};

// The leaf `b` at `step` (birth_step <= step < death_step), dt = 1 / rate: age, x0 + v age and
// the shrunk size; every other field as born.
LeafState leaf_at(const LeafBirth& b, std::int64_t step, double dt);
inline constexpr double kLeafShrink = 0.5;  // size at the end of the lifetime = (1 - 0.5) size0

// Leaf id = (tree << 48) | (emitter << 40) | index.
constexpr std::uint64_t leaf_id(int tree, int emitter, std::uint64_t index) {
    return (static_cast<std::uint64_t>(tree) << 48) | (static_cast<std::uint64_t>(emitter) << 40) |
           index;
}

class LeafSystem {
public:
    LeafSystem() = default;
    LeafSystem(const LeafParams& params, std::uint64_t seed, int tree_index, double dt);

    // Emits the leaves born at `step` at the tips (world space) under controls c (accumulating
    // rate * dt per emitter), and forgets leaves dead by then (amortised).
    void emit(std::int64_t step, const mapping::ControlSample& c, double velocity_unit_m_s,
              const std::array<Vec3, kBranchCount>& tips_world);

    // The leaves alive at `step` (>= the last emit step), in birth order, with position, age and
    // size at that step.
    std::vector<LeafState> snapshot(std::int64_t step) const;
    // The leaves born since the last call, in birth order (what the cache stores).
    std::vector<LeafBirth> take_births();
    std::size_t live() const { return m_live; }  // alive after the last emit
    std::uint64_t emitted(int emitter) const { return m_count[static_cast<std::size_t>(emitter)]; }
    std::size_t peak_live() const { return m_peak; }

    // The leaf born as `index` of `emitter` at `tip` under controls c (pure function of its key),
    // at age 0; and the number of steps it lives (it is gone at birth step + steps_to_live).
    LeafState make_leaf(int emitter, std::uint64_t index, const Vec3& tip,
                        const mapping::ControlSample& c, double velocity_unit_m_s) const;
    std::int64_t steps_to_live(const LeafState& born) const;

private:
    using Particle = LeafBirth;
    LeafParams m_params;
    double m_dt = 1.0 / 200.0;
    std::uint64_t m_seed = 1;
    int m_tree = 0;
    std::array<double, kBranchCount> m_accumulator{};
    std::array<std::uint64_t, kBranchCount> m_count{};
    std::vector<Particle> m_particles;    // may still hold dead ones (compacted every 64 steps)
    std::size_t m_untaken = 0;            // m_particles[m_untaken..] not yet take_births()
    std::vector<std::uint32_t> m_deaths;  // ring: number of leaves dying at each future step
    std::size_t m_live = 0, m_peak = 0;
};

}  // namespace iamatree::sim
