#include "sim/leaves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace iamatree::sim {
namespace {

const std::array<Vec3, 3> kTips = {Vec3(0.5, 0, 1.3), Vec3(-0.25, 0.43, 1.3),
                                   Vec3(-0.25, -0.43, 1.3)};
constexpr double kDt = 1.0 / 200;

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
    LeafSystem s(p, 7, 0, kDt);
    double integral = 0.0;
    for (int k = 1; k <= 6000; ++k) {
        const double r = 0.5 + 0.5 * std::sin(k * 0.01);  // varying Time Effort
        s.emit(k, controls(r), 0.5, kTips);
        integral += p.rate_max * r * kDt;
    }
    for (int e = 0; e < 3; ++e) EXPECT_NEAR(static_cast<double>(s.emitted(e)), integral, 1.0);
    EXPECT_EQ(s.live(), s.snapshot(6000).size());
}

TEST(Leaves, VelocityIsConstantAfterBirthAndXAdvancesByVdt) {
    LeafParams p;
    p.rate_max = 50.0;
    LeafSystem s(p, 3, 1, kDt);
    std::map<std::uint64_t, LeafState> prev;
    std::size_t checked = 0;
    for (int k = 1; k < 2000; ++k) {
        // Controls change every step: born leaves must not notice.
        s.emit(k, controls(1.0, -0.5 - 1.5 * (k % 7) / 6.0, 0.01 * (k % 3) / 2.0), 0.5, kTips);
        std::map<std::uint64_t, LeafState> now;
        for (const LeafState& l : s.snapshot(k)) {
            auto it = prev.find(l.id);
            if (it != prev.end()) {
                EXPECT_EQ(l.velocity, it->second.velocity);
                const Vec3 expect =
                    it->second.position + l.velocity * kDt;  // x(t+dt) = x(t) + v dt
                EXPECT_NEAR(glm::length(l.position - expect), 0.0, 1e-12);
                EXPECT_LT(l.size, it->second.size);  // the older the smaller
                EXPECT_NEAR(l.age_s, it->second.age_s + kDt, 1e-12);
                ++checked;
            }
            now[l.id] = l;
        }
        prev = std::move(now);
    }
    EXPECT_GT(checked, 1000u);
    LeafState l = s.make_leaf(0, 5, kTips[0], controls(1.0), 0.5);
    EXPECT_LT(l.velocity.z, 0.0);
    EXPECT_LE(std::abs(l.velocity.x), 0.01 * 0.5);
    EXPECT_LE(glm::length(l.position - kTips[0]), p.birth_radius + 1e-12);
}

TEST(Leaves, DrawsAreKeyedBySeedTreeEmitterAndIndex) {
    LeafParams p;
    LeafSystem a(p, 11, 2, kDt), b(p, 11, 2, kDt), c(p, 12, 2, kDt);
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
    LeafSystem s(p, 1, 0, kDt);
    s.emit(0, controls(1.0, -1.0, 0.0), 0.5, kTips);
    const auto born = s.snapshot(0);
    ASSERT_EQ(born.size(), 3u);
    const double life = born[0].lifetime_s;  // ~1.3 m at 0.5 m/s
    EXPECT_NEAR(life, born[0].position.z / 0.5, 1e-9);
    int k = 1;
    for (; k < 10000; ++k) {
        s.emit(k, controls(0.0), 0.5, kTips);
        const auto live = s.snapshot(k);
        if (live.empty()) break;
        for (const auto& l : live) EXPECT_GT(l.position.z, 0.0);
    }
    EXPECT_NEAR(k * kDt, life, 0.1);
    EXPECT_EQ(s.live(), 0u);
    // A fixed lifetime ends earlier.
    p.lifetime_s = 0.5;
    LeafSystem q(p, 1, 0, kDt);
    q.emit(0, controls(1.0), 0.5, kTips);
    EXPECT_EQ(q.snapshot(99).size(), 3u);
    EXPECT_TRUE(q.snapshot(100).empty());
}

}  // namespace
}  // namespace iamatree::sim
