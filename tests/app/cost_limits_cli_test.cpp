// Limits checked before the work starts: a motion's duration (analysis frames), a render's film
// and a scene's live leaves. Each over-limit input fails at once (exit 2, under a watchdog) with
// a located message naming the limit and the option that raises it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "motion/bvh_test_util.h"
#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

constexpr double kWatchdogS = 5.0;

fs::path write(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
    return p;
}

// The humanoid test BVH with another frame time.
std::string bvh_with_frame_time(int frames, const std::string& frame_time) {
    std::string s = motion::testing::humanoid_bvh(frames);
    const std::string from = "Frame Time: 0.0333333";
    s.replace(s.find(from), from.size(), "Frame Time: " + frame_time);
    return s;
}

std::string one_tree_scene(const fs::path& motion, const std::string& extra = "") {
    return "[[tree]]\nname = \"t\"\nmotion = \"" + motion.string() + "\"\n" + extra +
           "[camera]\nposition = [0, -5, 1.2]\nlook_at = [0, 0, 1]\n"
           "[render]\nwidth = 16\nheight = 12\nspp = 1\nframes = \"1\"\n";
}

void expect_input_error(const test::CliResult& r, const std::string& located,
                        const std::string& option) {
    ASSERT_FALSE(r.timed_out) << "not refused up front";
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("iamatree: error: " + located), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(expected at most"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
}

TEST(CostLimitsCli, HoursLongMotionIsRefusedBeforeResampling) {
    const fs::path dir = test::temp_dir();
    // 200 frames of 60 s: 3.3 h, 2.4 million frames at 200 Hz.
    const fs::path bvh = write(dir / "slow.bvh", bvh_with_frame_time(200, "60"));
    const auto r =
        test::run_cli({"analyze", bvh.string(), "-o", (dir / "out").string()}, kWatchdogS);
    expect_input_error(r, bvh.string() + ": the motion lasts 11940 s", "--max-duration");
    EXPECT_NE(r.err.find("2388000 analysis frames at 200 Hz"), std::string::npos) << r.err;
    // A scene on it fails the same way before simulating.
    const fs::path scene = write(dir / "s.toml", one_tree_scene(bvh));
    expect_input_error(test::run_cli({"simulate", scene.string()}, kWatchdogS), bvh.string(),
                       "--max-duration");
}

TEST(CostLimitsCli, MaxDurationIsTheLimit) {
    const fs::path dir = test::temp_dir();
    const fs::path bvh = write(dir / "long.bvh", bvh_with_frame_time(41, "1"));  // 40 s
    expect_input_error(
        test::run_cli({"analyze", bvh.string(), "--max-duration", "39", "-o", (dir / "a").string()},
                      kWatchdogS * 4),
        bvh.string(), "--max-duration");
    const auto ok = test::run_cli(
        {"analyze", bvh.string(), "--max-duration", "40", "-o", (dir / "b").string()});
    EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(CostLimitsCli, HugeFilmIsRefusedBeforeSimulating) {
    const fs::path dir = test::temp_dir();
    const fs::path motion = test::source_dir() / "motions" / "happy.bvh";
    const fs::path scene = write(dir / "s.toml", one_tree_scene(motion));
    const auto r = test::run_cli(
        {"render", scene.string(), "--res", "16384x16384", "-o", (dir / "o.exr").string()},
        kWatchdogS);
    expect_input_error(r, scene.string() + ": render.width × render.height = 16384 × 16384",
                       "--max-film-gib");
    EXPECT_NE(r.err.find("render.width/height"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.exr"));
    // The same film under a raised limit passes the check (listing frames only: no render).
    const auto listed = test::run_cli(
        {"render", scene.string(), "--res", "16384x16384", "--max-film-gib", "64", "--list-frames"},
        kWatchdogS * 4);
    EXPECT_EQ(listed.exit_code, 0) << listed.err;
}

TEST(CostLimitsCli, TooManyLeavesAreRefusedBeforeSimulating) {
    const fs::path dir = test::temp_dir();
    const fs::path motion = test::source_dir() / "motions" / "happy.bvh";
    std::string trees;
    for (int i = 0; i < 200; ++i)
        trees += "[[tree]]\nname = \"t" + std::to_string(i) + "\"\nmotion = \"" + motion.string() +
                 "\"\nposition = [" + std::to_string(i) +
                 ", 0, 0]\n[tree.leaves]\nrate_max = " + (i == 7 ? "10000" : "2000") + "\n";
    const fs::path scene = write(dir / "forest.toml", trees);
    const auto r = test::run_cli({"simulate", scene.string()}, kWatchdogS);
    // 199 × 3 × 2000 × 60 + 3 × 10000 × 60, located at the biggest tree's [[tree]] (line 43).
    expect_input_error(r, scene.string() + ":43: up to 73440000 live leaves over 200 tree(s)",
                       "--max-leaves");
    EXPECT_NE(r.err.find("tree 't7'"), std::string::npos) << r.err;
    expect_input_error(test::run_cli({"render", scene.string()}, kWatchdogS),
                       scene.string() + ":43", "--max-leaves");
    // The demo tree under a tiny limit: the option is the limit.
    const fs::path one = write(dir / "one.toml", one_tree_scene(motion));
    expect_input_error(
        test::run_cli({"simulate", one.string(), "--max-leaves", "1000"}, kWatchdogS),
        one.string() + ":1: up to 36000 live leaves", "--max-leaves");
}

}  // namespace
}  // namespace iamatree
