#pragma once
// Bit-for-bit comparison of simulation states (tests): every double and float compared by its
// bits, so "identical" means a render from it is identical.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "mapping/control_fields.h"
#include "sim/frame_state.h"

namespace iamatree::sim {

inline void expect_same_bits(double a, double b, const char* what) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b))
        << what << ": " << a << " vs " << b;
}
inline void expect_same_bits(const Vec3& a, const Vec3& b, const char* what) {
    for (int i = 0; i < 3; ++i) expect_same_bits(a[i], b[i], what);
}
inline void expect_same_bits(const Vec3f& a, const Vec3f& b, const char* what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(std::bit_cast<std::uint32_t>(a[i]), std::bit_cast<std::uint32_t>(b[i])) << what;
}

inline void expect_identical(const LeafState& a, const LeafState& b) {
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.emitter, b.emitter);
    expect_same_bits(a.position, b.position, "leaf position");
    expect_same_bits(a.velocity, b.velocity, "leaf velocity");
    expect_same_bits(a.age_s, b.age_s, "leaf age");
    expect_same_bits(a.lifetime_s, b.lifetime_s, "leaf lifetime");
    expect_same_bits(a.size, b.size, "leaf size");
    expect_same_bits(a.hue_control, b.hue_control, "leaf hue");
    expect_same_bits(a.value_control, b.value_control, "leaf value");
    expect_same_bits(a.albedo, b.albedo, "leaf albedo");
}

inline void expect_identical(const TreeState& a, const TreeState& b) {
    for (int p = 0; p < kParticleCount; ++p) {
        expect_same_bits(a.particles[p], b.particles[p], "particle");
        expect_same_bits(a.velocities[p], b.velocities[p], "velocity");
    }
    for (int s = 0; s < kBranchCount; ++s) {
        expect_same_bits(a.splines[s].p0, b.splines[s].p0, "spline p0");
        expect_same_bits(a.splines[s].m0, b.splines[s].m0, "spline m0");
        expect_same_bits(a.splines[s].p1, b.splines[s].p1, "spline p1");
        expect_same_bits(a.splines[s].m1, b.splines[s].m1, "spline m1");
    }
    mapping::for_each_control_field([&](mapping::Parameter, auto member) {
        expect_same_bits(a.controls.*member, b.controls.*member, "control");
    });
    ASSERT_EQ(a.leaves.size(), b.leaves.size());
    for (std::size_t i = 0; i < a.leaves.size(); ++i) expect_identical(a.leaves[i], b.leaves[i]);
}

inline void expect_identical(const FrameState& a, const FrameState& b) {
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.step, b.step);
    expect_same_bits(a.time_s, b.time_s, "time");
    ASSERT_EQ(a.trees.size(), b.trees.size());
    for (std::size_t t = 0; t < a.trees.size(); ++t) expect_identical(a.trees[t], b.trees[t]);
}

}  // namespace iamatree::sim
