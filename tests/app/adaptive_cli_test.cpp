// `iamatree render --noise-threshold / --min-spp` (adaptive sampling): the sample count AOV in
// the EXR, and bad values rejected with exit 2 before any rendering.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

const std::string kSkyScene = test::ground_sky_scene(32, 24, 32);

TEST(AdaptiveCli, NoiseThresholdRendersAndReportsTheMeanSpp) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "sky.toml", kSkyScene);
    const auto r = test::run_cli({"render", scene.string(), "-o", (dir / "a.exr").string(),
                                  "--noise-threshold", "0.05", "--min-spp", "8", "--stats-json",
                                  (dir / "stats.json").string(), "--progress", "lines"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("adaptive: mean "), std::string::npos) << r.out;
    EXPECT_NE(read_file(dir / "stats.json").find("\"mean_spp\""), std::string::npos);
    EXPECT_NE(read_file(dir / "a.exr").find("sampleCount"), std::string::npos);
    EXPECT_NE(read_file(dir / "a.exr").find("noiseThreshold"), std::string::npos);
}

TEST(AdaptiveCli, BadValuesExitWith2) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "sky.toml", kSkyScene);
    const std::string out = (dir / "b.exr").string();
    const std::vector<std::vector<std::string>> bad = {
        {"--noise-threshold", "-0.1"},
        {"--noise-threshold", "2"},
        {"--noise-threshold", "x"},
        {"--min-spp", "-1"},
        {"--min-spp", "33"},  // more than spp = 32, the maximum
        {"-D", "render.noise_threshold=1.5"},
        {"-D", "render.min_spp=64"},
    };
    for (const auto& extra : bad) {
        std::vector<std::string> args = {"render", scene.string(), "-o", out};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = test::run_cli(args);
        EXPECT_EQ(r.exit_code, 2) << extra[0] << " " << extra[1] << ": " << r.err;
        EXPECT_NE(r.err.find("iamatree: error"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
}

}  // namespace
}  // namespace iamatree
