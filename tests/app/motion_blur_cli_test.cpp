// render's motion blur from the command line: a cache holds the shutter states `simulate` made
// (render --cache with that shutter is the in-process render, bit for bit); another shutter
// re-simulates and says so; a bad --shutter is refused.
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

TEST(MotionBlurCli, ACacheHoldsItsShutterAndAnotherShutterReSimulates) {
    const fs::path dir = test::temp_dir();
    const std::string scene = (test::source_dir() / "scenes/character.toml").string();
    const std::string cache = (dir / "c.cache").string();
    const auto sim = test::run_cli({"simulate", scene, "-o", cache});  // the default 180°
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    auto render = [&](const std::string& out, std::vector<std::string> extra) {
        std::vector<std::string> args = {
            "render", scene,   "--frames", "120", "--res",
            "48x27",  "--spp", "2",        "-o",  (dir / out).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return test::run_cli(args);
    };
    const auto fresh = render("fresh.exr", {});
    const auto cached = render("cached.exr", {"--cache", cache});
    const auto sharp = render("sharp.exr", {"--cache", cache, "--shutter", "0"});
    ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
    ASSERT_EQ(cached.exit_code, 0) << cached.err;
    ASSERT_EQ(sharp.exit_code, 0) << sharp.err;
    // The cache's shutter states are this render's: no re-simulation, the same blurred frame.
    EXPECT_EQ(cached.err.find("motion-blur states"), std::string::npos) << cached.err;
    EXPECT_EQ(cached.err.find("simulating"), std::string::npos) << cached.err;
    EXPECT_EQ(slurp(dir / "fresh.png"), slurp(dir / "cached.png"));
    // Another shutter cannot use them: it re-simulates and says so; sharp differs from blurred.
    EXPECT_NE(sharp.err.find("motion-blur states are for camera.shutter = 0.5, this render 0"),
              std::string::npos)
        << sharp.err;
    EXPECT_NE(slurp(dir / "fresh.png"), slurp(dir / "sharp.png"));
    // A cache simulated sharp serves sharp renders as they are.
    const std::string sharp_cache = (dir / "sharp.cache").string();
    ASSERT_EQ(
        test::run_cli({"simulate", scene, "-o", sharp_cache, "-D", "camera.shutter=0"}).exit_code,
        0);
    const auto from_sharp = render("from_sharp.exr", {"--cache", sharp_cache, "--shutter", "0"});
    ASSERT_EQ(from_sharp.exit_code, 0) << from_sharp.err;
    EXPECT_EQ(from_sharp.err.find("motion-blur states"), std::string::npos) << from_sharp.err;
    EXPECT_EQ(slurp(dir / "sharp.png"), slurp(dir / "from_sharp.png"));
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
