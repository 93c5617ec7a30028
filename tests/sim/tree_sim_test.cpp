#include "sim/tree_sim.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace iamatree::sim {
namespace {

TreeParams params() {
    TreeParams p;
    p.name = "t";
    p.apex = Vec3(1.0, 2.0, 1.0);
    for (int i = 0; i < 3; ++i) {
        const double a = 2 * kPi * i / 3;
        p.tips[static_cast<std::size_t>(i)] =
            p.apex + glm::normalize(Vec3(std::cos(a), std::sin(a), 0.6)) * 0.6;
    }
    return p;
}

TEST(TreeSim, NoInputStaysExactlyAtRestFor6000Steps) {
    TreeSim s(params(), mapping::Controls::constant(mapping::ControlSample{}, 200.0, 6001));
    const TreeState s0 = s.state();
    for (int k = 0; k < 6000; ++k) s.step();
    const TreeState s1 = s.state();
    for (int p = 0; p < kParticleCount; ++p)
        EXPECT_EQ(s1.particles[static_cast<std::size_t>(p)],
                  s0.particles[static_cast<std::size_t>(p)]);
    for (int b = 0; b < 3; ++b)
        EXPECT_EQ(s1.velocities[static_cast<std::size_t>(kTip0 + b)], Vec3(0.0));
    EXPECT_TRUE(s1.leaves.empty());
    EXPECT_EQ(s1.particles[kTip0], params().tips[0]);
}

TEST(TreeSim, BreathingAndBendingMoveTheTips) {
    std::vector<mapping::ControlSample> c(2000);
    for (std::size_t k = 0; k < c.size(); ++k) {
        c[k].rest_length_scale = 1.0 + 0.2 * std::sin(k / 200.0 * 2.0);
        c[k].center_offset = Vec3(0.1 * std::sin(k / 200.0 * 3.0), 0.0, 0.0);
        c[k].m1_z = -1.5;
    }
    TreeSim s(params(), mapping::Controls(200.0, c, 0.5));
    double max_dev = 0.0;
    for (int k = 0; k < 1999; ++k) {
        s.step();
        max_dev = std::max(max_dev, glm::length(s.state().particles[kTip0] - params().tips[0]));
    }
    EXPECT_GT(max_dev, 0.05);
    EXPECT_LT(max_dev, 1.0);
    const TreeState st = s.state();
    EXPECT_EQ(st.splines[1].p0, params().apex);
    EXPECT_EQ(st.splines[1].p1, st.particles[kTip0 + 1]);
    EXPECT_EQ(st.splines[1].m0, Vec3(0, 0, 1));
    EXPECT_EQ(st.splines[1].m1, Vec3(0, 0, -1.5));
}

TEST(TreeSim, GuardReportsTheStepAndSpring) {
    std::vector<mapping::ControlSample> c(400);
    for (auto& x : c) x.spring_factor = 1e6;  // far beyond the mapping's limits
    c[0].center_offset = Vec3(0.3, 0, 0);
    for (std::size_t k = 1; k < c.size(); ++k) c[k].center_offset = Vec3(k % 2 ? -0.3 : 0.3, 0, 0);
    TreeSim s(params(), mapping::Controls(200.0, c, 0.5));
    try {
        for (int k = 0; k < 399; ++k) s.step();
        FAIL() << "expected the stability guard";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("unstable at step"), std::string::npos) << m;
        EXPECT_NE(m.find("spring "), std::string::npos) << m;
    }
}

TEST(TreeSim, DeterministicAcrossRuns) {
    std::vector<mapping::ControlSample> c(1000);
    for (std::size_t k = 0; k < c.size(); ++k) {
        c[k].leaf_rate = 0.5 + 0.5 * std::sin(k * 0.05);
        c[k].leaf_spread = 0.01;
        c[k].center_offset = Vec3(0.05 * std::sin(k * 0.02), 0.03, 0);
    }
    TreeSim a(params(), mapping::Controls(200.0, c, 0.5)),
        b(params(), mapping::Controls(200.0, c, 0.5));
    for (int k = 0; k < 999; ++k) a.step(), b.step();
    const TreeState sa = a.state(), sb = b.state();
    ASSERT_EQ(sa.leaves.size(), sb.leaves.size());
    ASSERT_GT(sa.leaves.size(), 10u);
    for (std::size_t i = 0; i < sa.leaves.size(); ++i) {
        EXPECT_EQ(sa.leaves[i].id, sb.leaves[i].id);
        EXPECT_EQ(sa.leaves[i].position, sb.leaves[i].position);
    }
    EXPECT_EQ(sa.particles[kTip0 + 2], sb.particles[kTip0 + 2]);
}

}  // namespace
}  // namespace iamatree::sim
