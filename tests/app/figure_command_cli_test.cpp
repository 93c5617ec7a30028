// `iamatree figure` through the real binary: two small synth performers in a scene, the panels'
// frames from their own timelines, the numbers, the two-panel PNG, and located errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

// A scene with a happy and a sad tree playing 4 s synth performances.
fs::path make_scene(const fs::path& dir) {
    for (const char* e : {"happy", "sad"}) {
        const auto r = test::run_cli({"synth", "--emotion", e, "--seconds", "4", "-o",
                                      (dir / (std::string(e) + ".bvh")).string()});
        EXPECT_EQ(r.exit_code, 0) << r.err;
    }
    std::string scene;
    for (const char* e : {"happy", "sad"})
        scene += std::string("[[tree]]\nname = \"") + e + "\"\nmotion = \"" + e +
                 ".bvh\"\ncalibration = \"scene\"\n[tree.leaves]\nrate_max = 300.0\n";
    scene += "[render]\nwidth = 64\nheight = 72\nspp = 2\nfps = 25\n";
    return test::write_text(dir / "two.toml", scene);
}

std::string figure_text(const std::string& at = "grabbing_the_box:end",
                        const std::string& sad_seconds = "4", const std::string& extra = "") {
    return "scene = \"two.toml\"\nat = \"" + at +
           "\"\n"
           "[[panel]]\ntree = \"happy\"\nlabel = \"Happy\"\n"
           "performer = { emotion = \"happy\", seconds = 4 }\n"
           "[[panel]]\ntree = \"sad\"\nlabel = \"Sad\"\n"
           "performer = { emotion = \"sad\", seconds = " +
           sad_seconds +
           " }\n"
           "[[contrast]]\nquantity = \"branch_m1z\"\nlarger = \"sad\"\nsmaller = \"happy\"\n" +
           extra;
}

// The panels go through the scene's own display transform, an OpenColorIO view included (they
// were written with the built-in curve whatever render.view said).
TEST(FigureCli, PanelsUseTheScenesOcioView) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = make_scene(dir);
    const std::string config = (test::source_dir() / "tests/data/ocio/config.ocio").string();
    test::write_text(
        scene, read_file(scene) + "view = \"ocio:Standard\"\nocio_config = \"" + config + "\"\n");
    test::write_text(dir / "fig.toml", figure_text());
    const fs::path out = dir / "fig.png";
    const auto r = test::run_cli({"figure", (dir / "fig.toml").string(), "-o", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_file(dir / "fig.happy.png").find("ocio:Standard (display sRGB"),
              std::string::npos);
}

TEST(FigureCli, PanelsAtTheirPerformersMomentsWithNumbers) {
    const fs::path dir = test::temp_dir();
    make_scene(dir);
    test::write_text(dir / "fig.toml", figure_text());
    const fs::path out = dir / "out" / "fig.png";
    const auto r = test::run_cli({"figure", (dir / "fig.toml").string(), "-o", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* f : {"fig.png", "fig.happy.png", "fig.sad.png", "fig.json"})
        EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
    EXPECT_NE(r.out.find("branch_m1z: Sad"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("% of"), std::string::npos) << r.out;
    const auto j = nlohmann::json::parse(read_file(dir / "out" / "fig.json"));
    ASSERT_EQ(j["panels"].size(), 2u);
    const double th = j["panels"][0]["time_s"], ts = j["panels"][1]["time_s"];
    EXPECT_NE(th, ts);  // each performer's own timeline
    EXPECT_GT(th, 4.0 * 0.4);
    EXPECT_LT(th, 4.0 * 0.75);
    EXPECT_EQ(j["panels"][0]["frame"].get<int>(), static_cast<int>(std::lround(th * 25.0)));
    EXPECT_EQ(j["panels"][1]["performer"],
              "iamatree synth --emotion sad --seconds 4 --seed 1 --rate 200");
    ASSERT_EQ(j["contrasts"].size(), 1u);
    const double share = j["contrasts"][0]["share_of_frames"];
    EXPECT_GE(share, 0.0);
    EXPECT_LE(share, 1.0);
    EXPECT_GT(j["contrasts"][0]["frames_counted"].get<int>(), 90);
    // --measure-only: the numbers, no image.
    const fs::path m = dir / "m" / "fig.png";
    const auto r2 =
        test::run_cli({"figure", (dir / "fig.toml").string(), "-o", m.string(), "--measure-only"});
    ASSERT_EQ(r2.exit_code, 0) << r2.err;
    EXPECT_FALSE(fs::exists(m));
    const auto j2 = nlohmann::json::parse(read_file(dir / "m" / "fig.json"));
    EXPECT_EQ(j2["contrasts"], j["contrasts"]);
}

TEST(FigureCli, BadFilesAreLocatedErrors) {
    const fs::path dir = test::temp_dir();
    make_scene(dir);
    auto run = [&](const std::string& text) {
        test::write_text(dir / "bad.toml", text);
        return test::run_cli({"figure", (dir / "bad.toml").string(), "--measure-only", "-o",
                              (dir / "o" / "x.png").string()});
    };
    // Unknown phase, point: the `at` line.
    auto r = run(figure_text("dancing:end"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.toml:2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("grabbing_the_box"), std::string::npos) << r.err;
    r = run(figure_text("incantations:soon"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("unknown point"), std::string::npos) << r.err;
    // The motion is not the named performance: the panel's line and the matching command.
    r = run(figure_text("grabbing_the_box:end", "5"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.toml:7"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--seconds 5"), std::string::npos) << r.err;
    // A tree the scene lacks; a contrast on no panel; an unknown quantity; an unknown key.
    std::string t = figure_text();
    t.replace(t.find("tree = \"sad\""), 12, "tree = \"oak\"");
    t.replace(t.find("larger = \"sad\""), 14, "larger = \"oak\"");
    r = run(t);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no tree 'oak'"), std::string::npos) << r.err;
    r = run(figure_text("grabbing_the_box:end", "4",
                        "[[contrast]]\nquantity = \"tip_spread\"\nlarger = \"oak\"\nsmaller = "
                        "\"happy\"\n"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.toml:17"), std::string::npos) << r.err;
    r = run(figure_text("grabbing_the_box:end", "4",
                        "[[contrast]]\nquantity = \"beauty\"\nlarger = \"sad\"\nsmaller = "
                        "\"happy\"\n"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("leaf_lightness"), std::string::npos) << r.err;
    r = run(figure_text() + "colour = 1\n");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o"));
}

}  // namespace
}  // namespace iamatree
