#pragma once
// One tree over time: the lattice (RK4) + the leaf system, stepped at the controls' rate
// (the analysis rate, dt = 1 / rate_hz), with a stability guard.
#include <array>
#include <cstdint>
#include <string>

#include "mapping/controls.h"
#include "sim/frame_state.h"
#include "sim/lattice.h"
#include "sim/leaves.h"

namespace iamatree::sim {

struct TreeParams {
    std::string name = "tree";
    int tree_index = 0;  // position in the scene (part of leaf ids and random keys)
    std::uint64_t seed = 1;
    Vec3 apex{0.0, 0.0, 1.0};               // trunk top, world
    std::array<Vec3, kBranchCount> tips{};  // branch tips at rest, world
    LeafParams leaves;
};

// Explosion limit: a spring longer than this many times its rest length (or any non-finite value)
// stops the simulation with an error naming the tree, frame and spring.
inline constexpr double kExplodeStretch = 10.0;

class TreeSim {
public:
    TreeSim(const TreeParams& params, mapping::Controls controls);

    // Advances one step (dt = 1 / rate). Throws an input error on an unstable state.
    void step();
    std::int64_t step_index() const { return m_step; }
    double time_s() const { return static_cast<double>(m_step) / m_controls.rate_hz(); }
    double dt() const { return 1.0 / m_controls.rate_hz(); }
    // Steps in the controls (the motion's analysis frames - 1).
    std::int64_t natural_steps() const { return m_controls.size() - 1; }
    const mapping::Controls& controls() const { return m_controls; }
    const Lattice& lattice() const { return m_lattice; }
    const LeafSystem& leaves() const { return m_leaves; }

    // The state now (world space), splines included; the live leaves unless with_leaves is
    // false (motion-blur instants need only the branches).
    TreeState state(bool with_leaves = true) const;

private:
    StageInputs inputs_at(std::int64_t k, double frac) const;
    void check_stable() const;

    TreeParams m_params;
    mapping::Controls m_controls;
    Lattice m_lattice;
    LeafSystem m_leaves;
    std::int64_t m_step = 0;
};

}  // namespace iamatree::sim
