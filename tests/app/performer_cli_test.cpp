// `iamatree render` with [[performer]] sections: bad sections are `iamatree: error:` with the
// scene line and exit 2; a performer-only scene takes its length from the motion and renders in
// both renderers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

std::string happy() { return (test::source_dir() / "motions/happy.bvh").string(); }

const char* kCameraAndRender =
    "[camera]\nposition = [0, -5, 1.1]\nlook_at = [0, 0, 0.9]\n"
    "[render]\nwidth = 48\nheight = 32\nspp = 2\n";

void expect_input_error(const std::string& body, const std::string& where,
                        const std::string& what) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "bad.toml", body);
    const auto r = test::run_cli({"render", scene.string(), "-o", (dir / "x.png").string()});
    EXPECT_EQ(r.exit_code, 2) << body << "\n" << r.err;
    EXPECT_NE(r.err.find("iamatree: error: " + scene.string() + where), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(PerformerCli, BadPerformerSectionsExitTwoWithTheLine) {
    const std::string m = "motion = \"" + happy() + "\"\n";
    expect_input_error("[[performer]]\n" + m + "bone_radious = 0.1\n", ":3", "bone_radious");
    expect_input_error("[[performer]]\n" + m + "scale = -1\n", ":3", "scale");
    expect_input_error("[[performer]]\nmotion = \"missing.bvh\"\n", ":2", "file not found");
    expect_input_error("[[performer]]\nname = \"x\"\n", ":", "motion");
    expect_input_error("[[performer]]\n" + m + "material = \"velvet\"\n", ":", "velvet");
    expect_input_error("[[performer]]\n" + m + "\nunits = \"furlongs\"\n", ":4", "furlongs");
    expect_input_error("[[performer]]\n" + m + "up_axis = \"w\"\n", ":3", "up_axis");
    expect_input_error("[[performer]]\n" + m + "position = \"left\"\n", ":3", "position");
}

TEST(PerformerCli, APerformerAloneSetsTheLengthAndRendersInBothRenderers) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(
        dir / "alone.toml", "[[performer]]\nmotion = \"" + happy() + "\"\n" + kCameraAndRender);
    // happy.bvh: 4800 frames at 200 Hz -> 600 output frames at 25 fps, the middle one by default.
    const auto list = test::run_cli({"render", scene.string(), "--list-frames"});
    ASSERT_EQ(list.exit_code, 0) << list.err;
    EXPECT_EQ(list.out, "300\n");
    const auto late = test::run_cli(
        {"render", scene.string(), "--frames", "600", "-o", (dir / "late.png").string()});
    EXPECT_EQ(late.exit_code, 2) << late.err;
    EXPECT_NE(late.err.find("frames 0-599"), std::string::npos) << late.err;
    for (const std::string renderer : {"path", "raster"}) {
        const auto r = test::run_cli({"render", scene.string(), "--frames", "40", "--renderer",
                                      renderer, "-o", (dir / (renderer + ".png")).string()});
        if (renderer == "raster" && r.exit_code == 1) GTEST_SKIP() << "no GL here: " << r.err;
        ASSERT_EQ(r.exit_code, 0) << renderer << ": " << r.err;
        EXPECT_TRUE(fs::exists(dir / (renderer + ".png")));
    }
}

TEST(PerformerCli, ACachedAnimationStillDrawsThePerformer) {
    // The cache holds the trees only; the performer is rebuilt from its motion, identically.
    const fs::path dir = test::temp_dir();
    const std::string scene = (test::source_dir() / "scenes/character.toml").string();
    const auto sim = test::run_cli({"simulate", scene, "-o", (dir / "c.cache").string()});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    // The cache holds the default shutter's motion-blur states (motion_blur_cli_test).
    const std::vector<std::string> common = {"render", scene,   "--frames", "100",
                                             "--res",  "64x36", "--spp",    "2"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = common;
        args.insert(args.end(), extra.begin(), extra.end());
        return test::run_cli(args);
    };
    const auto fresh = with({"-o", (dir / "fresh.png").string()});
    const auto cached =
        with({"--cache", (dir / "c.cache").string(), "-o", (dir / "cached.png").string()});
    ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
    ASSERT_EQ(cached.exit_code, 0) << cached.err;
    std::ifstream a(dir / "fresh.png", std::ios::binary), b(dir / "cached.png", std::ios::binary);
    const std::string fa((std::istreambuf_iterator<char>(a)), {}),
        fb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(fa.empty());
    EXPECT_EQ(fa, fb);
    // Without the performer the frame differs: the figure is really drawn from the cache path.
    const auto bare = with({"--cache", (dir / "c.cache").string(), "-D", "performer[0].scale=0.001",
                            "-o", (dir / "bare.png").string()});
    ASSERT_EQ(bare.exit_code, 0) << bare.err;
    std::ifstream c(dir / "bare.png", std::ios::binary);
    EXPECT_NE(fa, std::string((std::istreambuf_iterator<char>(c)), {}));
}

}  // namespace
}  // namespace iamatree
