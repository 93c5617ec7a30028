// 30 s of one tree at 200 Hz: 6000 RK4 steps of the lattice + three leaf emitters at the default
// rate_max = 200 /s with a Time Effort control swinging over [0, 1] (mean 0.5), controls varying
// every step as real descriptors do. Reports the peak number of live leaves.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/tree_sim.h"

namespace {
using namespace iamatree;

mapping::Controls busy_controls() {
    std::vector<mapping::ControlSample> c(6001);
    for (std::size_t k = 0; k < c.size(); ++k) {
        const double t = static_cast<double>(k) / 200.0;
        c[k].center_offset = Vec3(0.08 * std::sin(1.3 * t), 0.05 * std::sin(0.7 * t), 0.0);
        c[k].rest_length_scale = 1.0 + 0.15 * std::sin(0.9 * t);
        c[k].spring_factor = 0.02 + 0.015 * std::sin(0.4 * t);
        c[k].m1_z = -1.0 - 0.5 * std::sin(0.5 * t);
        c[k].leaf_rate = 0.5 + 0.5 * std::sin(2.0 * t);
        c[k].leaf_vz = -1.0 - 0.5 * std::sin(0.3 * t);
        c[k].leaf_spread = 0.005 + 0.005 * std::sin(t);
    }
    return mapping::Controls(200.0, std::move(c), 0.5);
}

sim::TreeParams tree() {
    sim::TreeParams p;
    p.apex = Vec3(0, 0, 1.0);
    for (int i = 0; i < 3; ++i) {
        const double a = 2 * kPi * i / 3;
        p.tips[static_cast<std::size_t>(i)] =
            p.apex + glm::normalize(Vec3(std::cos(a), std::sin(a), 0.6)) * 0.6;
    }
    return p;
}

void BM_Simulate30s(benchmark::State& state) {
    const mapping::Controls controls = busy_controls();
    std::size_t peak = 0;
    for (auto _ : state) {
        sim::TreeSim s(tree(), controls);
        for (int k = 0; k < 6000; ++k) s.step();
        peak = s.leaves().peak_live();
        benchmark::DoNotOptimize(s.lattice().tip_positions());
    }
    state.counters["peak_live_leaves"] = static_cast<double>(peak);
}
BENCHMARK(BM_Simulate30s)->Unit(benchmark::kMillisecond);

}  // namespace
