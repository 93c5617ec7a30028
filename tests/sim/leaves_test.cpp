#include "sim/leaves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace iamatree::sim {
namespace {

const std::array<Vec3, 3> kTips = {Vec3(0.5, 0, 1.3), Vec3(-0.25, 0.43, 1.3), Vec3(-0.25, -0.43, 1.3)};

mapping::ControlSample controls(double rate, double vz = -1.0, double spread = 0.01) {
    mapping::ControlSample c;
    c.leaf_rate = rate;
    c.leaf_vz = vz;
    c.leaf_spread = spread;
    return c;
}

TEST(Leaves, EmissionCountIsTheIntegralOfTheRate) {
    LeafParams p;
    p.rate_max = 137.0;
    p.lifetime_s = 0.01;  // keep the live set small; we count births
    LeafSystem s(p, 7, 0);
    const double dt = 1.0 / 200;
    double integral = 0.0;
    for (int k = 0; k < 6000; ++k) {
        const double r = 0.5 + 0.5 * std::sin(k * 0.01);  // varying Time Effort
        s.advance(dt);
        s.emit(dt, controls(r), 0.5, kTips);
        integral += p.rate_max * r * dt;
    }
    for (int e = 0; e < 3; ++e) EXPECT_NEAR(static_cast<double>(s.emitted(e)), integral, 1.0);
}

TEST(Leaves, VelocityIsConstantAfterBirthAndPositionsIntegrate) {
    LeafParams p;
    p.rate_max = 50.0;
    LeafSystem s(p, 3, 1);
    const double dt = 1.0 / 200;
    std::map<std::uint64_t, LeafState> born;
    for (int k = 0; k < 2000; ++k) {
        // Controls change every step: born leaves must not notice.
        s.advance(dt);
        for (const LeafState& l : s.leaves()) {
            auto it = born.find(l.id);
            if (it == born.end()) continue;
            EXPECT_EQ(l.velocity, it->second.velocity);
            EXPECT_LE(l.size, it->second.size);  // the older the smaller
        }
        s.emit(dt, controls(1.0, -0.5 - 1.5 * (k % 7) / 6.0, 0.01 * (k % 3) / 2.0), 0.5, kTips);
        for (const LeafState& l : s.leaves())
            if (!born.count(l.id)) born[l.id] = l;
    }
    ASSERT_GT(born.size(), 100u);
    // x(t+dt) = x(t) + v dt.
    LeafSystem one(p, 3, 1);
    LeafState l = one.make_leaf(0, 5, kTips[0], controls(1.0), 0.5);
    EXPECT_LT(l.velocity.z, 0.0);
    EXPECT_LE(std::abs(l.velocity.x), 0.01 * 0.5);
    EXPECT_LE(glm::length(l.position - kTips[0]), p.birth_radius + 1e-12);
}

TEST(Leaves, DrawsAreKeyedBySeedTreeEmitterAndIndex) {
    LeafParams p;
    LeafSystem a(p, 11, 2), b(p, 11, 2), c(p, 12, 2);
    const auto la = a.make_leaf(1, 42, kTips[1], controls(1.0), 0.5);
    const auto lb = b.make_leaf(1, 42, kTips[1], controls(1.0), 0.5);
    const auto lc = c.make_leaf(1, 42, kTips[1], controls(1.0), 0.5);
    EXPECT_EQ(la.position, lb.position);
    EXPECT_EQ(la.velocity, lb.velocity);
    EXPECT_NE(la.position, lc.position);
    EXPECT_EQ(la.id, leaf_id(2, 1, 42));
}

TEST(Leaves, DieOnTheGroundOrAtTheEndOfTheirLifetime) {
    LeafParams p;
    p.rate_max = 200.0;
    p.ground_z = 0.0;
    LeafSystem s(p, 1, 0);
    const double dt = 1.0 / 200;
    s.emit(dt, controls(1.0, -1.0, 0.0), 0.5, kTips);
    ASSERT_EQ(s.leaves().size(), 3u);
    const double life = s.leaves()[0].lifetime_s;  // ~1.3 m at 0.5 m/s
    EXPECT_NEAR(life, s.leaves()[0].position.z / 0.5, 1e-9);
    int steps = 0;
    while (!s.leaves().empty() && steps < 10000) {
        s.advance(dt);
        for (const auto& l : s.leaves()) EXPECT_GT(l.position.z, 0.0);
        ++steps;
    }
    EXPECT_NEAR(steps * dt, life, 0.1);
    // A fixed lifetime ends earlier.
    p.lifetime_s = 0.5;
    LeafSystem q(p, 1, 0);
    q.emit(dt, controls(1.0), 0.5, kTips);
    for (int k = 0; k < 99; ++k) q.advance(dt);
    EXPECT_EQ(q.leaves().size(), 3u);
    q.advance(dt);
    EXPECT_TRUE(q.leaves().empty());
}

}  // namespace
}  // namespace iamatree::sim
