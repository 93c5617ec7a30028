// Descriptor cost on a 6000-frame (30 s), 22-joint synthetic capture at 200 Hz, one thread.
//   BM_DescriptorsOnly: finite differences + every descriptor (buffers reused across iterations,
//                       as in a streaming analysis), CoM precomputed.
//   BM_AnalyzeMotion:   analyze_motion end to end (resample copy, CoM, allocation of the table).
#include <benchmark/benchmark.h>

#include "descriptors/analysis.h"
#include "descriptors/bounding_volume.h"
#include "descriptors/com_offset.h"
#include "descriptors/extensiveness.h"
#include "descriptors/flow_effort.h"
#include "descriptors/shape_directional.h"
#include "descriptors/space_effort.h"
#include "descriptors/synthetic_motion.h"
#include "descriptors/time_effort.h"
#include "descriptors/weight_effort.h"
#include "motion/center_of_mass.h"

namespace {
using namespace iamatree;
using namespace iamatree::descriptors;

void BM_DescriptorsOnly(benchmark::State& state) {
    const motion::Motion m = test::stick_figure(6000, 200.0);
    const SeriesView x{m.positions.data(), m.frame_count, m.point_count()};
    const std::vector<Vec3> com = motion::center_of_mass(m);
    const JointSet joints = skeleton_joints(m);
    const JointSet hands =
        uniform_joints({m.role(motion::Role::LeftHand), m.role(motion::Role::RightHand)});
    std::vector<int> eff;
    for (motion::Role r : {motion::Role::LeftHand, motion::Role::RightHand, motion::Role::LeftAnkle,
                           motion::Role::RightAnkle, motion::Role::LeftShoulder,
                           motion::Role::RightShoulder, motion::Role::Head})
        eff.push_back(m.role(r));
    Kinematics kin;
    std::vector<Vec3> off;
    std::vector<double> bv, sd, fl, te, te1, sp, wt, ext, per;
    ShapeScratch shs;
    WindowScratch ws;
    SpaceScratch ss;
    for (auto _ : state) {
        central_differences(x, 1.0 / 200.0, kin);
        com_offset(x, com, m.role(motion::Role::Pelvis), m.role(motion::Role::LeftHip),
                   m.role(motion::Role::RightHip), off);
        bounding_volume(x, joints, bv);
        shape_directional(kin, hands, 10, shs, sd);
        flow_effort(kin, joints, 20, WindowAlign::Trailing, per, ws, fl);
        aggregated_acceleration(kin, joints, per);
        time_effort(kin, per, 10, WindowAlign::Trailing, ws, te);
        time_effort(kin, per, 1, WindowAlign::Trailing, ws, te1);
        space_effort(x, joints, 10, WindowAlign::Trailing, ss, sp);
        weight_effort(kin, joints, 20, WindowAlign::Trailing, per, wt);
        extensiveness(x, com, eff, ext);
        benchmark::DoNotOptimize(ext.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * m.frame_count);
}
BENCHMARK(BM_DescriptorsOnly)->Unit(benchmark::kMillisecond);

void BM_AnalyzeMotion(benchmark::State& state) {
    const motion::Motion m = test::stick_figure(6000, 200.0);
    for (auto _ : state) {
        DescriptorTable t = analyze_motion(m);
        benchmark::DoNotOptimize(t.columns.size());
    }
    state.SetItemsProcessed(state.iterations() * m.frame_count);
}
BENCHMARK(BM_AnalyzeMotion)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
// The CoM model (motion module) on the same capture, to separate its cost from the descriptors'.
void BM_CenterOfMass(benchmark::State& state) {
    const iamatree::motion::Motion m = iamatree::test::stick_figure(6000, 200.0);
    for (auto _ : state) {
        auto com = iamatree::motion::center_of_mass(m);
        benchmark::DoNotOptimize(com.data());
    }
}
BENCHMARK(BM_CenterOfMass)->Unit(benchmark::kMillisecond);
}  // namespace
