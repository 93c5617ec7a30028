#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

bool starts_with_bytes(const fs::path& p, const std::string& magic) {
    if (!fs::exists(p)) return false;
    return read_file(p).rfind(magic, 0) == 0;
}
const std::string kExrMagic("\x76\x2f\x31\x01", 4);
const std::string kPngMagic("\x89PNG", 4);

// Ground and sky only: exercises the whole render path without motions.
const std::string kEmptyScene = test::ground_sky_scene(32, 24, 2);

// One tree driven by the repository's demo performance (skipped if it is absent).
std::string tree_scene(const fs::path& motion) {
    return "[[tree]]\nname = \"t\"\nmotion = \"" + motion.string() +
           "\"\ncalibration = \"scene\"\n" +
           "[camera]\nposition = [0, -5, 1.2]\nlook_at = [0, 0, 1]\n[render]\nwidth = 32\nheight = "
           "24\nspp = 2\n" +
           "frames = \"20\"\n";
}

TEST(RenderCli, RendersATinySceneToExrAndPng) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "tiny.toml", kEmptyScene);
    const auto r =
        test::run_cli({"render", scene.string(), "-o", (dir / "out/tiny.exr").string(),
                       "--stats-json", (dir / "stats.json").string(), "--progress", "lines"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_TRUE(starts_with_bytes(dir / "out/tiny.exr", kExrMagic));
    EXPECT_TRUE(starts_with_bytes(dir / "out/tiny.png", kPngMagic));
    EXPECT_NE(r.out.find("Saved: '"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Mrays/s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Fra:0 Sample 2/2"), std::string::npos) << r.out;
    const std::string stats = read_file(dir / "stats.json");
    EXPECT_NE(stats.find("\"mrays_per_s\""), std::string::npos);
    for (const auto& e : fs::directory_iterator(dir / "out"))  // no temporaries left behind
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

// The quick start's main job (README) at a thumbnail's cost: the default scene with everything
// it turns on (camera framed over the whole animation, 180° motion blur, five trees).
TEST(RenderCli, TheDefaultSceneRenders) {
    const fs::path dir = test::temp_dir();
    const auto r = test::run_cli({"render", (test::source_dir() / "scenes/figure1.toml").string(),
                                  "--res", "32x18", "--spp", "1", "-o",
                                  (dir / "figure1.exr").string(), "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_TRUE(starts_with_bytes(dir / "figure1.exr", kExrMagic));
    EXPECT_TRUE(starts_with_bytes(dir / "figure1.png", kPngMagic));
}

TEST(RenderCli, FrameRangesUsePaddedPatternsAndSkipExisting) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "tiny.toml", kEmptyScene);
    const std::string out = (dir / "seq/shot.exr").string();
    auto r =
        test::run_cli({"render", scene.string(), "--frames", "1-3x2", "-o", out, "--res", "16x12"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "seq/shot.0001.exr"));
    EXPECT_TRUE(fs::exists(dir / "seq/shot.0003.png"));
    EXPECT_FALSE(fs::exists(dir / "seq/shot.0002.exr"));
    r = test::run_cli({"render", scene.string(), "--frames", "1-3x2", "-o", out, "--res", "16x12",
                       "--skip-existing"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Skipped: '"), std::string::npos) << r.out;
    r = test::run_cli({"render", scene.string(), "--frames", "5", "-o",
                       (dir / "h/x.$F4.exr").string(), "--res", "16x12"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "h/x.0005.exr"));
}

TEST(RenderCli, ListFramesPrintsTheCanonicalRange) {
    const fs::path scene = test::write_text(test::temp_dir() / "tiny.toml", kEmptyScene);
    const auto r =
        test::run_cli({"render", scene.string(), "--frames", "1,2,3,10-20:5", "--list-frames"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "1-3,10-20x5\n");
}

TEST(RenderCli, BadInputExitsTwoWithFileAndLine) {
    const fs::path dir = test::temp_dir();
    const fs::path bad = test::write_text(dir / "bad.toml", "[render]\nwidth = 32\nsamples = 4\n");
    auto r = test::run_cli({"render", bad.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.toml:3: unknown key 'render.samples'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown key"), std::string::npos) << r.err;

    const fs::path scene = test::write_text(dir / "tiny.toml", kEmptyScene);
    r = test::run_cli({"render", scene.string(), "--frames", "9-1"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("frames"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "--res", "12by9"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--res"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "-D", "render.spp"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("key=value"), std::string::npos) << r.err;
    r = test::run_cli({"render", (dir / "missing.toml").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_FALSE(fs::exists(fs::current_path() / "output/missing.exr"));
}

TEST(RenderCli, RendersATreeFromTheDemoPerformance) {
    const fs::path motion = test::source_dir() / "motions/happy.bvh";
    if (!fs::exists(motion)) GTEST_SKIP() << "motions/happy.bvh not in the repository yet";
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "tree.toml", tree_scene(motion));
    const auto r = test::run_cli({"render", scene.string(), "-o", (dir / "tree.exr").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(starts_with_bytes(dir / "tree.exr", kExrMagic));
    EXPECT_TRUE(starts_with_bytes(dir / "tree.png", kPngMagic));
}

TEST(RenderCli, ExportsObjAndEmbreeXml) {
    const fs::path motion = test::source_dir() / "motions/happy.bvh";
    const fs::path dir = test::temp_dir();
    const bool with_tree = fs::exists(motion);
    const fs::path scene =
        test::write_text(dir / "s.toml", with_tree ? tree_scene(motion) : std::string(kEmptyScene));
    auto r = test::run_cli({"export", scene.string(), "--frame", "10", "--format", "obj", "-o",
                            (dir / "obj").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string obj = read_file(dir / "obj/s.0010.obj");
    EXPECT_NE(obj.find("mtllib s.0010.mtl"), std::string::npos);
    EXPECT_NE(obj.find("o ground"), std::string::npos);
    if (with_tree) EXPECT_NE(obj.find("o tree0_bark"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "obj/s.0010.mtl"));
    const std::string camera_json = read_file(dir / "obj/s.0010.camera.json");
    if (with_tree)  // every OpenPBR value the renderer honours, for rebuilding the materials
                    // elsewhere
        for (const char* key :
             {"\"base_metalness\"", "\"base_diffuse_roughness\"", "\"subsurface_weight\"",
              "\"specular_roughness\"", "\"geometry_opacity\""})
            EXPECT_NE(camera_json.find(key), std::string::npos) << key;

    r = test::run_cli({"export", scene.string(), "--frame", "10", "--format", "embree-xml", "-o",
                       (dir / "xml").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string xml = read_file(dir / "xml/s.0010.xml");
    EXPECT_NE(xml.find("<scene>"), std::string::npos);
    EXPECT_NE(xml.find("<QuadMesh>"), std::string::npos);
    const std::string ecs = read_file(dir / "xml/s.0010.ecs");
    EXPECT_NE(ecs.find("-i s.0010.xml"), std::string::npos);
    EXPECT_NE(ecs.find("--vp "), std::string::npos);

    r = test::run_cli({"export", scene.string(), "--format", "fbx"});
    EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace iamatree
