// render's motion blur from the command line: --shutter 0 renders sharp frames from a cache
// alone; with a shutter, render --cache warns that the cache holds no shutter states and
// re-simulates, giving the same image as a render without the cache; a bad --shutter is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_support.h"

namespace iamatree {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(MotionBlurCli, CacheWithAShutterReSimulatesAndSaysSo) {
    const fs::path dir = test::temp_dir();
    const std::string scene = (test::source_dir() / "scenes/character.toml").string();
    const auto sim = test::run_cli({"simulate", scene, "-o", (dir / "c.cache").string()});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    auto render = [&](const std::string& out, std::vector<std::string> extra) {
        std::vector<std::string> args = {
            "render", scene,   "--frames", "120", "--res",
            "48x27",  "--spp", "2",        "-o",  (dir / out).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return test::run_cli(args);
    };
    const auto fresh = render("fresh.exr", {});
    const auto cached = render("cached.exr", {"--cache", (dir / "c.cache").string()});
    const auto sharp =
        render("sharp.exr", {"--cache", (dir / "c.cache").string(), "--shutter", "0"});
    ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
    ASSERT_EQ(cached.exit_code, 0) << cached.err;
    ASSERT_EQ(sharp.exit_code, 0) << sharp.err;
    EXPECT_NE(cached.err.find("holds no motion-blur states"), std::string::npos) << cached.err;
    EXPECT_EQ(sharp.err.find("motion-blur"), std::string::npos) << sharp.err;
    EXPECT_EQ(fresh.err.find("motion-blur"), std::string::npos) << fresh.err;
    // The re-simulated, blurred frame is the fresh one; the sharp frame differs from both.
    EXPECT_EQ(slurp(dir / "fresh.png"), slurp(dir / "cached.png"));
    EXPECT_NE(slurp(dir / "fresh.png"), slurp(dir / "sharp.png"));
}

TEST(MotionBlurCli, ShutterOutOfRangeIsRefused) {
    const fs::path dir = test::temp_dir();
    const std::string scene = (test::source_dir() / "scenes/character.toml").string();
    const auto r =
        test::run_cli({"render", scene, "--shutter", "1.5", "-o", (dir / "x.png").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    const auto d =
        test::run_cli({"render", scene, "-D", "camera.shutter=-1", "-o", (dir / "y.png").string()});
    EXPECT_EQ(d.exit_code, 2) << d.err;
    EXPECT_NE(d.err.find("camera.shutter"), std::string::npos) << d.err;
}

}  // namespace
}  // namespace iamatree
