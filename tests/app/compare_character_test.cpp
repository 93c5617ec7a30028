// `compare SCENE --conditions character,raster,path`: the character condition draws the
// scene's [[performer]] stick figures alone (render.subjects = "performers", raster renderer),
// the tree conditions draw the trees alone; the character is in the mosaics, not the metrics.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

std::string happy() { return (test::source_dir() / "motions/happy.bvh").string(); }

std::string tree_and_performer() {
    return "[[tree]]\nmotion = \"" + happy() +
           "\"\nposition = [0.8, 0, 0]\n"
           "[[performer]]\nmotion = \"" +
           happy() +
           "\"\nposition = [-0.8, 0, 0]\n"
           "[camera]\nposition = [0, -6, 1.1]\nlook_at = [0, 0, 0.9]\n"
           "[render]\nwidth = 48\nheight = 32\nspp = 1\n";
}

TEST(CompareCharacter, ThreeConditionsEachShowOneSubject) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "both.toml", tree_and_performer());
    const fs::path out = dir / "cmp";
    const auto r = test::run_cli({"compare", scene.string(), "--frames", "40", "-o", out.string(),
                                  "--conditions", "character,raster,path", "--spp", "1"});
    if (r.exit_code == 1 && r.err.find("GL") != std::string::npos)
        GTEST_SKIP() << "no GL here: " << r.err;
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json s = nlohmann::json::parse(read_file(out / "summary.json"));
    ASSERT_EQ(s["conditions"].size(), 3u);
    EXPECT_EQ(s["conditions"][0]["renderer"], "raster");
    EXPECT_EQ(s["conditions"][0]["subjects"], "performers");
    EXPECT_EQ(s["conditions"][0]["compared"], false);
    EXPECT_EQ(s["conditions"][1]["subjects"], "trees");
    EXPECT_EQ(s["conditions"][2]["subjects"], "trees");
    EXPECT_EQ(s["reference"], "path");
    ASSERT_EQ(s["comparisons"].size(), 1u) << "only raster is measured against path";
    EXPECT_EQ(s["comparisons"][0]["condition"], "raster");
    const std::string csv = read_file(out / "metrics.csv");
    EXPECT_EQ(csv.find("character"), std::string::npos) << csv;
    // The stick figure and the tree are different pictures (same renderer, other subject).
    const std::string character = read_file(out / "character" / "both.0040.png");
    const std::string raster = read_file(out / "raster" / "both.0040.png");
    EXPECT_FALSE(character.empty());
    EXPECT_NE(character, raster);
    EXPECT_TRUE(fs::exists(out / "mosaic" / "both.0040.png"));
}

TEST(CompareCharacter, ASceneWithoutPerformerIsRefusedBeforeRendering) {
    const fs::path dir = test::temp_dir();
    const fs::path scene =
        test::write_text(dir / "tree.toml", "[[tree]]\nmotion = \"" + happy() +
                                                "\"\n[render]\nwidth = 16\nheight = 16\nspp = 1\n");
    const fs::path out = dir / "cmp";
    auto r = test::run_cli({"compare", scene.string(), "--frames", "0", "-o", out.string(),
                            "--conditions", "path,character"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("has no [[performer]] section"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "path")) << "nothing rendered before the check";
    r = test::run_cli({"compare", scene.string(), "--frames", "0", "-o", out.string(),
                       "--conditions", "character,character@seed=2"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("expected a tree condition too"), std::string::npos) << r.err;
}

TEST(CompareCharacter, RenderSubjectsDropsTheOtherSubject) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "both.toml", tree_and_performer());
    // The performer alone takes its length from its motion; the scene is not simulated.
    auto r = test::run_cli(
        {"render", scene.string(), "-D", "render.subjects=performers", "--list-frames"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("simulating"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "-D", "render.subjects=bushes", "--list-frames"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("subjects"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace iamatree
