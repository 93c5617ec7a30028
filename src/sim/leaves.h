#pragma once
// Leaf particles (paper: "a particle emitter is attached to each end of each branch ... random
// position ... velocity constant once emitted ... x(t+dt) = x(t) + v dt").
//   rate   = rate_max * leaf_rate control (Time Effort T=1), fractional particles accumulated
//   v      = unit * (U(-1,1) spread, U(-1,1) spread, leaf_vz)   fixed at birth
//            (spread from Space Effort T=10, leaf_vz from Time Effort T=10; unit in m/s)
//   x0     = tip + birth_radius * (uniform point in the unit ball)
//   size   = size0 * (1 - 0.5 age / lifetime)   ("the older the smaller")
//   death  : z <= ground, or age >= lifetime; lifetime = leaves.lifetime_s, or when 0 the time
//            the leaf needs to reach the ground from its birth height (capped at 60 s)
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
inline constexpr double kLeafShrink = 0.5;  // size at the end of the lifetime = (1 - 0.5) size0

// Leaf id = (tree << 48) | (emitter << 40) | index.
constexpr std::uint64_t leaf_id(int tree, int emitter, std::uint64_t index) {
    return (static_cast<std::uint64_t>(tree) << 48) | (static_cast<std::uint64_t>(emitter) << 40) | index;
}

class LeafSystem {
public:
    LeafSystem() = default;
    LeafSystem(const LeafParams& params, std::uint64_t seed, int tree_index);

    // Moves every live leaf by v dt, ages it, removes the dead (order kept).
    void advance(double dt);
    // Emits this step's leaves at the tips (world space) under controls c.
    void emit(double dt, const mapping::ControlSample& c, double velocity_unit_m_s,
              const std::array<Vec3, kBranchCount>& tips_world);

    const std::vector<LeafState>& leaves() const { return m_leaves; }
    std::uint64_t emitted(int emitter) const { return m_count[static_cast<std::size_t>(emitter)]; }
    std::size_t peak_live() const { return m_peak; }

    // The leaf born as `index` of `emitter` at `tip` under controls c (pure function of its key).
    LeafState make_leaf(int emitter, std::uint64_t index, const Vec3& tip, const mapping::ControlSample& c,
                        double velocity_unit_m_s) const;

private:
    LeafParams m_params;
    std::uint64_t m_seed = 1;
    int m_tree = 0;
    std::array<double, kBranchCount> m_accumulator{};
    std::array<std::uint64_t, kBranchCount> m_count{};
    std::vector<LeafState> m_leaves;
    std::size_t m_peak = 0;
};

}  // namespace iamatree::sim
