#pragma once
// The simulation's state at one output frame, as pure data (world space: Z up, metres, seconds).
// This is what the cache stores (docs/CACHE.md) and what pipeline/ turns into FrameGeometry.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"
#include "mapping/controls.h"

namespace iamatree::sim {

// Lattice particle indices: the apex (fixed at the trunk top), the three branch tips (integrated),
// the centre particle (kinematic, driven by the Root->CoM offset).
inline constexpr int kApex = 0;
inline constexpr int kTip0 = 1;  // tips are kTip0 + b, b = 0..2
inline constexpr int kCentre = 4;
inline constexpr int kParticleCount = 5;
inline constexpr int kBranchCount = 3;
inline constexpr int kSpringCount = 9;

// One branch's Hermite curve of the paper's equation (1) (scene/hermite.h).
struct SplineState {
    Vec3 p0{0.0}, m0{0.0, 0.0, 1.0}, p1{0.0}, m1{0.0, 0.0, -1.0};
};

struct LeafState {
    std::uint64_t id = 0;  // (tree << 48) | (emitter << 40) | index: stable across frames
    int emitter = 0;       // branch tip 0..2
    Vec3 position{0.0};
    Vec3 velocity{0.0};  // m/s, constant after birth
    double age_s = 0.0;
    double lifetime_s =
        0.0;            // fixed at birth: the tree's lifetime, or the time to reach the ground
    double size = 0.0;  // quad edge [m] (shrinks with age)
    double hue_control = 0.5, value_control = 0.5;  // colour controls recorded at birth, [0, 1]
    Vec3f albedo{0.0f};  // linear Rec.709, filled by pipeline/ from the tree's palette
};

// Controls in effect at the frame (informative: lets a cache reader see why the tree looks so).
using ControlSnapshot = mapping::ControlSample;

struct TreeState {
    std::array<Vec3, kParticleCount> particles{};
    std::array<Vec3, kParticleCount> velocities{};
    std::array<SplineState, kBranchCount> splines{};
    ControlSnapshot controls;
    std::vector<LeafState> leaves;  // live leaves, in birth order
};

// Motion blur: the trees at one instant inside a frame's shutter (pipeline/shutter_states.h),
// blended linearly between the two simulation steps around it; no leaves (they move at constant
// velocity, so the frame's own leaves carry their motion).
struct ShutterState {
    double time_s = 0.0;
    std::vector<TreeState> trees;  // in scene order, leaves empty
};

struct FrameState {
    int frame = 0;
    double time_s = 0.0;
    std::int64_t step = 0;         // simulation step (at the analysis rate) this frame samples
    std::vector<TreeState> trees;  // in scene order
    // Equally spaced instants from shutter open to close (2 or more), or empty = a sharp frame.
    // Not stored in the cache (docs/CACHE.md): render --cache with a shutter re-simulates.
    std::vector<ShutterState> shutter;
};

// Per-tree data that does not change over time (enough to build FrameGeometry from a cache alone).
struct TreeInfo {
    std::string name;
    Vec3 trunk_p0{0.0}, trunk_p1{0.0, 0.0, 1.0};
    double trunk_radius_base = 0.07, trunk_radius_top = 0.045;
    std::array<double, kBranchCount> branch_radius_base{}, branch_radius_tip{};
    std::string bark_material = "bark", leaf_material = "leaf";
};

}  // namespace iamatree::sim
