// Loading + forward kinematics of a 6000-frame, 22-joint BVH (Bandai-like: a dummy root and 21
// joints, 6 channels each, 132 values per frame, about 7 MB), generated once into the temp
// directory. Baselines measured in the same run: reading the file into memory, and parsing
// every number with strtod (the least any text reader must do).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "motion/bvh_motion.h"
#include "motion/bvh_reader.h"
#include "motion/resample.h"

namespace {

using namespace iamatree;

const std::string& bench_file() {
    static const std::string path = [] {
        const auto p = std::filesystem::temp_directory_path() / "iamatree_bench_6000x22.bvh";
        // Skeleton: joint_Root > Hips > Spine > Chest > Neck > Head, Chest > arms (4 each), Hips >
        // legs (4 each).
        struct J {
            const char* name;
            int parent;
            double x, y, z;
        };
        const J joints[] = {{"joint_Root", -1, 0, 0, 0},      {"Hips", 0, 0, 94, 0},
                            {"Spine", 1, 0, 15.7, 0},         {"Chest", 2, 0, 9, 0},
                            {"Neck", 3, 0, 16.4, 0},          {"Head", 4, 0, 6.5, 0},
                            {"Shoulder_L", 3, 5, 13, 0},      {"UpperArm_L", 6, 5.3, 0, 0},
                            {"LowerArm_L", 7, 24.3, 0, 0},    {"Hand_L", 8, 22.3, 0, 0},
                            {"Shoulder_R", 3, -5, 13, 0},     {"UpperArm_R", 10, -5.3, 0, 0},
                            {"LowerArm_R", 11, -24.3, 0, 0},  {"Hand_R", 12, -22.3, 0, 0},
                            {"UpperLeg_L", 1, 6.5, -2.2, 0},  {"LowerLeg_L", 14, 0, -39.1, 0},
                            {"Foot_L", 15, 0, -41, 0},        {"Toes_L", 16, 0, -8, 11.8},
                            {"UpperLeg_R", 1, -6.5, -2.2, 0}, {"LowerLeg_R", 18, 0, -39.1, 0},
                            {"Foot_R", 19, 0, -41, 0},        {"Toes_R", 20, 0, -8, 11.8}};
        constexpr int n = 22;
        std::string s = "HIERARCHY\n";
        // Emit depth-first with closing braces.
        std::vector<int> stack;
        auto close_to = [&](int parent) {
            while (!stack.empty() && stack.back() != parent) {
                s += std::string(2 * (stack.size() - 1), ' ') + "}\n";
                stack.pop_back();
            }
        };
        for (int i = 0; i < n; ++i) {
            close_to(joints[i].parent);
            const std::string ind(2 * stack.size(), ' ');
            char buf[512];
            std::snprintf(
                buf, sizeof buf,
                "%s%s %s\n%s{\n%s  OFFSET %g %g %g\n%s  CHANNELS 6 Xposition Yposition Zposition "
                "Zrotation Xrotation Yrotation\n",
                ind.c_str(), i == 0 ? "ROOT" : "JOINT", joints[i].name, ind.c_str(), ind.c_str(),
                joints[i].x, joints[i].y, joints[i].z, ind.c_str());
            s += buf;
            stack.push_back(i);
            bool leaf = true;
            for (int k = i + 1; k < n; ++k) leaf = leaf && joints[k].parent != i;
            if (leaf)
                s += ind + "  End Site\n" + ind + "  {\n" + ind + "    OFFSET 0 5 0\n" + ind +
                     "  }\n";
        }
        close_to(-1);
        s += "MOTION\nFrames:\t6000\nFrame Time:\t0.0333333\n";
        char buf[64];
        for (int f = 0; f < 6000; ++f) {
            for (int i = 0; i < n; ++i) {
                const double t = f / 30.0;
                const double v[6] = {i == 1 ? 10 * std::sin(0.2 * t) : joints[i].x,
                                     joints[i].y,
                                     i == 1 ? 10 * std::cos(0.2 * t) : joints[i].z,
                                     i == 0 ? 0.0 : 30 * std::sin(t + i),
                                     i == 0 ? 0.0 : 20 * std::sin(1.3 * t + i),
                                     i == 0 ? 0.0 : 10 * std::cos(0.7 * t + i)};
                for (double x : v) {
                    std::snprintf(buf, sizeof buf, "%.6f ", x);
                    s += buf;
                }
            }
            s += "\n";
        }
        write_file_atomically(p, s);
        return p.string();
    }();
    return path;
}

void BM_ReadFileOnly(benchmark::State& state) {
    const std::string& path = bench_file();
    for (auto _ : state) {
        std::string text = read_file(path);
        benchmark::DoNotOptimize(text.data());
    }
}
BENCHMARK(BM_ReadFileOnly)->Unit(benchmark::kMillisecond);

// Baseline: read + strtod over every number of the MOTION section (no structure, no FK).
void BM_ReadAndStrtod(benchmark::State& state) {
    const std::string& path = bench_file();
    for (auto _ : state) {
        std::string text = read_file(path);
        const char* p = text.c_str() + text.find("Frame Time:") + 11;
        double sum = 0.0;
        char* end = nullptr;
        for (;;) {
            const double v = std::strtod(p, &end);
            if (end == p) break;
            sum += v;
            p = end;
        }
        benchmark::DoNotOptimize(sum);
    }
}
BENCHMARK(BM_ReadAndStrtod)->Unit(benchmark::kMillisecond);

void BM_ParseBvh(benchmark::State& state) {
    const std::string& path = bench_file();
    for (auto _ : state) {
        motion::BvhFile b = motion::read_bvh_file(path);
        benchmark::DoNotOptimize(b.values.data());
    }
}
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond);

// The figure of docs/PERFORMANCE.md: read + parse + FK + points/roles/units (load_motion).
void BM_LoadAndFk(benchmark::State& state) {
    const std::string& path = bench_file();
    for (auto _ : state) {
        motion::Motion m = motion::load_bvh_motion(path, {});
        benchmark::DoNotOptimize(m.positions.data());
    }
}
BENCHMARK(BM_LoadAndFk)->Unit(benchmark::kMillisecond);

void BM_ResampleTo200Hz(benchmark::State& state) {
    const motion::Motion m = motion::load_bvh_motion(bench_file(), {});
    for (auto _ : state) {
        motion::Motion r = motion::resample(m, 200.0);
        benchmark::DoNotOptimize(r.positions.data());
    }
}
BENCHMARK(BM_ResampleTo200Hz)->Unit(benchmark::kMillisecond);

}  // namespace
