// A BVH whose ROOT is not a body segment but a dummy above the hips carrying the forward travel
// (6 channels, one child: the hips) gives the same descriptors as the same motion with the
// travel on the hips: the dummy leaves the joint set (it used to enter as a 22nd joint with
// zero acceleration, scaling Flow and Time by 21/22) while its travel still moves every joint.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "descriptors/analysis.h"
#include "motion/bvh_test_util.h"
#include "motion/load_motion.h"
#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

constexpr int kFrames = 150;  // 5 s at 30 fps
constexpr int kBodyChannels = 6 + 3 * 20;

// Hips travel (cm) and a body that moves: every rotation channel swings at its own rate.
double travel_x(int f) { return 4.0 * f + 30.0 * std::sin(0.05 * f); }
double travel_z(int f) { return 1.5 * f; }
double body_channel(int f, int c) {
    if (c == 1) return 95.0 + 3.0 * std::sin(0.3 * f);  // hips bob
    if (c < 3) return 0.0;                              // x/z travel: added by the caller
    return 25.0 * std::sin(0.07 * f * (1 + c % 7) + c);
}

// The humanoid of bvh_test_util.h; with `dummy_root` it hangs below "ROOT joint_Root", which
// carries the travel, else the travel is on the hips' own position channels.
std::string bvh(bool dummy_root) {
    const std::string base = motion::testing::humanoid_bvh(1);
    std::string hierarchy = base.substr(0, base.find("MOTION"));
    if (dummy_root) {
        const std::string body = hierarchy.substr(hierarchy.find("ROOT Hips") + 5);
        hierarchy =
            "HIERARCHY\nROOT joint_Root\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition "
            "Yposition Zposition Zrotation Xrotation Yrotation\nJOINT " +
            body + "}\n";
    }
    std::string s =
        hierarchy + "MOTION\nFrames: " + std::to_string(kFrames) + "\nFrame Time: 0.0333333\n";
    char buf[32];
    for (int f = 0; f < kFrames; ++f) {
        std::string line;
        auto put = [&](double v) {
            std::snprintf(buf, sizeof buf, "%.9g ", v);
            line += buf;
        };
        if (dummy_root) {
            for (double v : {travel_x(f), 0.0, travel_z(f), 0.0, 0.0, 0.0}) put(v);
        }
        for (int c = 0; c < kBodyChannels; ++c) {
            double v = body_channel(f, c);
            if (!dummy_root && c == 0) v += travel_x(f);
            if (!dummy_root && c == 2) v += travel_z(f);
            put(v);
        }
        s += line + "\n";
    }
    return s;
}

TEST(DummyRoot, TravellingDummyRootLeavesTheDescriptorsUnchanged) {
    const fs::path dir = test::temp_dir();
    std::ofstream(dir / "plain.bvh") << bvh(false);
    std::ofstream(dir / "dummy.bvh") << bvh(true);
    const motion::Motion plain = motion::load_motion((dir / "plain.bvh").string());
    const motion::Motion dummy = motion::load_motion((dir / "dummy.bvh").string());
    ASSERT_EQ(dummy.point_names, plain.point_names) << "the dummy root is not a body point";

    const auto a = descriptors::analyze_motion(plain);
    const auto b = descriptors::analyze_motion(dummy);
    ASSERT_EQ(a.frame_count(), b.frame_count());
    ASSERT_EQ(a.columns.size(), b.columns.size());
    for (const auto& [name, col] : a.columns) {
        const auto& other = b.column(name);
        double worst = 0.0, scale = 0.0;
        for (std::size_t i = 0; i < col.size(); ++i) {
            if (std::isnan(col[i]) && std::isnan(other[i])) continue;
            worst = std::max(worst, std::abs(col[i] - other[i]));
            scale = std::max(scale, std::abs(col[i]));
        }
        EXPECT_LE(worst, 1e-9 * std::max(1.0, scale)) << name;
    }
    // The dummy's travel still moves the body (and so the CoM): ~6 m forward over the take.
    double travel = 0.0;
    for (const char* c : {"com_x", "com_y", "com_z"})
        travel += std::abs(b.column(c).back() - b.column(c).front());
    EXPECT_GT(travel, 3.0);
}

}  // namespace
}  // namespace iamatree
