// Invariants on every real capture in ../shared/motions/bandai (skipped when absent): MANIFEST
// frames/fps, constant bone lengths, feet near the floor, head above pelvis, stature 1.3-2.1 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>

#include "motion/bvh_motion.h"
#include "motion/center_of_mass.h"
#include "motion/load_motion.h"
#include "motion/resample.h"
#include "support/test_support.h"

namespace iamatree::motion {
namespace {

struct ManifestRow {
    int frames;
    double fps;
};

std::map<std::string, ManifestRow> read_manifest(const std::filesystem::path& path) {
    std::map<std::string, ManifestRow> rows;
    std::ifstream in(path);
    std::string line;
    // | `file.bvh` | content | style | emotion | frames | fps | ...
    const std::regex row(R"(^\| `([^`]+\.bvh)` \|[^|]*\|[^|]*\|[^|]*\| (\d+) \| (\d+) \|)");
    std::smatch m;
    while (std::getline(in, line))
        if (std::regex_search(line, m, row)) rows[m[1]] = {std::stoi(m[2]), std::stod(m[3])};
    return rows;
}

TEST(BvhRealCaptures, InvariantsOnEveryBandaiFile) {
    IAT_REQUIRE_SHARED(dir, "motions/bandai/MANIFEST.md");
    const auto manifest = read_manifest(dir);
    ASSERT_GE(manifest.size(), 10u);
    int checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.parent_path())) {
        if (entry.path().extension() != ".bvh") continue;
        SCOPED_TRACE(entry.path().filename().string());
        const BvhFile bvh = read_bvh_file(entry.path().string());
        const Motion m = bvh_to_motion(bvh, {});
        const auto it = manifest.find(entry.path().filename().string());
        ASSERT_NE(it, manifest.end());
        EXPECT_EQ(m.frame_count, it->second.frames);
        EXPECT_DOUBLE_EQ(m.fps, it->second.fps);
        EXPECT_EQ(m.units_in, "cm");
        EXPECT_GE(m.stature_m, 1.3);
        EXPECT_LE(m.stature_m, 2.1);
        EXPECT_EQ(m.find_point("joint_Root"), -1);
        EXPECT_EQ(m.point_names[m.role(Role::Pelvis)], "Hips");
        for (int r = 0; r < kRoleCount; ++r) {
            const Role role = static_cast<Role>(r);
            const bool tip = role == Role::HeadTop || role == Role::LeftHandTip ||
                             role == Role::RightHandTip || role == Role::LeftToeTip ||
                             role == Role::RightToeTip;
            if (!tip) {
                EXPECT_TRUE(m.has(role)) << role_name(role);
            }
        }
        // Bone lengths (point to its nearest point ancestor) constant over time, 1e-6 relative.
        std::vector<std::pair<int, int>> bones;
        for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
            const int a = m.find_point(bvh.joints[j].name);
            int p = bvh.joints[j].parent;
            while (p >= 0 && m.find_point(bvh.joints[p].name) < 0) p = bvh.joints[p].parent;
            if (a >= 0 && p >= 0) bones.emplace_back(a, m.find_point(bvh.joints[p].name));
        }
        double worst = 0.0;
        for (auto [a, b] : bones) {
            const double l0 = glm::length(m.at(0, a) - m.at(0, b));
            for (int f = 1; f < m.frame_count; ++f)
                worst = std::max(worst, std::abs(glm::length(m.at(f, a) - m.at(f, b)) - l0) /
                                            std::max(l0, 1e-9));
        }
        EXPECT_LT(worst, 1e-6);
        // Feet near the floor (z = 0), head above pelvis, in every frame.
        for (int f = 0; f < m.frame_count; ++f) {
            const double foot =
                std::min({m.at(f, m.role(Role::LeftAnkle)).z, m.at(f, m.role(Role::RightAnkle)).z,
                          m.at(f, m.role(Role::LeftToe)).z, m.at(f, m.role(Role::RightToe)).z});
            EXPECT_GT(foot, -0.05);
            EXPECT_LT(foot, 0.20);
            EXPECT_GT(m.at(f, m.role(Role::Head)).z, m.at(f, m.role(Role::Pelvis)).z + 0.2);
        }
        // CoM inside the body's height range, near the pelvis height.
        const auto com = center_of_mass(m);
        EXPECT_NEAR(com[0].z, m.at(0, m.role(Role::Pelvis)).z, 0.15);
        // Resampled to 200 Hz: duration kept, frame 0 unchanged.
        const Motion r = resample(m, 200.0);
        EXPECT_EQ(r.frame_count,
                  static_cast<int>(std::floor((m.frame_count - 1) / 30.0 * 200.0 + 1e-6)) + 1);
        EXPECT_NEAR(glm::length(r.at(0, 0) - m.at(0, 0)), 0.0, 1e-12);
        ++checked;
    }
    EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace iamatree::motion
