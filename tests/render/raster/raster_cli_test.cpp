// `iamatree render --renderer raster` end to end, in child processes: frames byte-identical for
// 1 and 2 llvmpipe threads, for EGL and OSMesa, and with or without the AOV pass (PNG-only
// output); bad options exit 2; a missing GL stack exits 1 with an iamatree error, never a crash.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/atomic_file.h"
#include "image/image_reader.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

// Sets an environment variable for the lifetime of the object (the child inherits it).
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : m_name(name) {
        if (const char* old = std::getenv(name)) m_old = old;
        setenv(name, value, 1);
    }
    ~ScopedEnv() {
        if (m_old)
            setenv(m_name, m_old->c_str(), 1);
        else
            unsetenv(m_name);
    }

private:
    const char* m_name;
    std::optional<std::string> m_old;
};

// One tree of the repository's demo performance, ground, sun and sky; 160×90.
fs::path write_scene(const fs::path& dir) {
    const fs::path motion = test::source_dir() / "motions/neutral.bvh";
    std::ofstream(dir / "tree.toml")
        << "[[tree]]\nname = \"t\"\nmotion = \"" << motion.string()
        << "\"\ncalibration = \"scene\"\n[tree.leaves]\nrate_max = 500.0\n"
        << "[camera]\nposition = [0, -4, 1.2]\nlook_at = [0, 0, 1]\n"
        << "[sun]\nelevation_deg = 40\nazimuth_deg = -120\n"
        << "[render]\nrenderer = \"raster\"\nwidth = 160\nheight = 90\nframes = \"150\"\n";
    return dir / "tree.toml";
}

struct Frame {
    test::CliResult run;
    std::string png;
    image::FloatImage exr;
};

Frame render(const fs::path& scene, const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"render",     scene.string(), "-o",
                                     out.string(), "--progress",   "none"};
    args.insert(args.end(), extra.begin(), extra.end());
    Frame f;
    f.run = test::run_cli(args);
    if (f.run.exit_code == 0) {
        f.png = read_file(fs::path(out).replace_extension(".png"));
        f.exr = image::read_float_image(out.string());
    }
    return f;
}

// Skips when the child could make no GL context at all (its error says which library).
#define IAT_REQUIRE_RENDERED(frame)                                                             \
    if ((frame).run.exit_code == 1 && (frame).run.err.find("cannot load") != std::string::npos) \
        GTEST_SKIP() << "no OpenGL library on this machine: " << (frame).run.err;               \
    ASSERT_EQ((frame).run.exit_code, 0) << (frame).run.err

TEST(RasterCli, FramesAreByteIdenticalAcrossThreadsAndBackends) {
    if (!fs::exists(test::source_dir() / "motions/neutral.bvh"))
        GTEST_SKIP() << "motions/neutral.bvh not in the repository";
    const fs::path dir = test::temp_dir();
    const fs::path scene = write_scene(dir);
    Frame one, two, osmesa;
    {
        ScopedEnv t("LP_NUM_THREADS", "1");
        one = render(scene, dir / "t1.exr");
    }
    IAT_REQUIRE_RENDERED(one);
    {
        ScopedEnv t("LP_NUM_THREADS", "2");
        two = render(scene, dir / "t2.exr");
        osmesa = render(scene, dir / "osmesa.exr", {"--gl-backend", "osmesa"});
    }
    ASSERT_EQ(two.run.exit_code, 0) << two.run.err;
    ASSERT_EQ(osmesa.run.exit_code, 0) << osmesa.run.err;
    EXPECT_NE(one.run.out.find("raster"), std::string::npos) << one.run.out;
    ASSERT_EQ(one.exr.pixels.size(), 160u * 90u * one.exr.channels);
    EXPECT_TRUE(one.exr.pixels == two.exr.pixels) << "EXR differs between 1 and 2 threads";
    EXPECT_TRUE(one.png == two.png) << "PNG differs between 1 and 2 threads";
    EXPECT_TRUE(one.exr.pixels == osmesa.exr.pixels) << "EXR differs between EGL and OSMesa";
    EXPECT_TRUE(one.png == osmesa.png) << "PNG differs between EGL and OSMesa";
    {  // a PNG-only render skips the AOV pass: the same picture, byte for byte
        ScopedEnv t("LP_NUM_THREADS", "2");
        const test::CliResult png_only = test::run_cli(
            {"render", scene.string(), "-o", (dir / "only.png").string(), "--progress", "none"});
        ASSERT_EQ(png_only.exit_code, 0) << png_only.err;
        EXPECT_FALSE(fs::exists(dir / "only.exr"));
    }
    EXPECT_TRUE(read_file(dir / "only.png") == one.png) << "PNG differs without the AOV pass";
    // Something was drawn: some pixels covered, some not.
    int covered = 0;
    for (int y = 0; y < one.exr.height; ++y)
        for (int x = 0; x < one.exr.width; ++x) covered += one.exr.at(x, y, 3) > 0.0f;
    EXPECT_GT(covered, 100);
    EXPECT_LT(covered, 160 * 90);
}

TEST(RasterCli, SkipExistingRecognisesRasterFramesOnly) {
    if (!fs::exists(test::source_dir() / "motions/neutral.bvh"))
        GTEST_SKIP() << "motions/neutral.bvh not in the repository";
    const fs::path dir = test::temp_dir();
    const fs::path scene = write_scene(dir);
    const Frame first = render(scene, dir / "f.exr");
    IAT_REQUIRE_RENDERED(first);
    const Frame again = render(scene, dir / "f.exr", {"--skip-existing"});
    ASSERT_EQ(again.run.exit_code, 0) << again.run.err;
    EXPECT_NE(again.run.out.find("Skipped:"), std::string::npos) << again.run.out;
    // The same scene path-traced is another frame: not skipped.
    const Frame path =
        render(scene, dir / "f.exr", {"--skip-existing", "--renderer", "path", "--spp", "1"});
    ASSERT_EQ(path.run.exit_code, 0) << path.run.err;
    EXPECT_EQ(path.run.out.find("Skipped:"), std::string::npos) << path.run.out;
}

TEST(RasterCli, BadOptionsExitTwo) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = write_scene(dir);
    for (const std::vector<std::string>& extra : {std::vector<std::string>{"--renderer", "rasta"},
                                                  {"--gl-device", "gpu"},
                                                  {"--gl-backend", "glx"},
                                                  {"-D", "render.msaa=3"},
                                                  {"-D", "render.renderer=\"x\""},
                                                  {"-D", "render.shadow_map=-1"}}) {
        const Frame f = render(scene, dir / "bad.exr", extra);
        EXPECT_EQ(f.run.exit_code, 2) << extra[0] << " " << extra[1] << ": " << f.run.err;
        EXPECT_NE(f.run.err.find("iamatree: error:"), std::string::npos) << f.run.err;
        EXPECT_FALSE(fs::exists(dir / "bad.exr"));
    }
}

TEST(RasterCli, MissingGlStackIsAClearErrorNotACrash) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = write_scene(dir);
    // glvnd finds no EGL vendor: the same as a machine without Mesa's EGL.
    ScopedEnv vendor("__EGL_VENDOR_LIBRARY_FILENAMES", (dir / "no-such-vendor.json").c_str());
    for (const char* device : {"llvmpipe", "any"}) {
        const Frame f = render(scene, dir / "none.exr", {"--gl-device", device});
        EXPECT_EQ(f.run.signal, 0);
        EXPECT_EQ(f.run.exit_code, 1) << f.run.err;
        EXPECT_NE(f.run.err.find("iamatree: error:"), std::string::npos) << f.run.err;
        EXPECT_NE(f.run.err.find("--gl-backend osmesa"), std::string::npos) << f.run.err;
        EXPECT_FALSE(fs::exists(dir / "none.exr"));
    }
}

}  // namespace
}  // namespace iamatree
