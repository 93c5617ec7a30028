// `iamatree check` and render --skip-existing on the world's failures: missing, truncated and
// overwritten frames, a changed motion file (stale), re-chunking and another thread count
// (nothing re-rendered), and a full disk (exit 2, nothing at a final path).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

// A one-tree scene on a copy of a demo motion, tiny frames.
fs::path tree_scene(const fs::path& dir) {
    fs::copy_file(test::source_dir() / "motions" / "sad.bvh", dir / "m.bvh",
                  fs::copy_options::overwrite_existing);
    std::ofstream(dir / "s.toml") << "[[tree]]\nmotion = \"m.bvh\"\n"
                                     "[render]\nwidth = 48\nheight = 27\nspp = 1\n";
    return dir / "s.toml";
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

TEST(CheckCli, MissingTornAndStaleFramesAreFoundAndRedone) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = tree_scene(dir);
    const std::string pattern = (dir / "f.####.exr").string();
    auto render = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = {"render", scene.string(),    "--frames",   "0-5", "-o",
                                      pattern,  "--skip-existing", "--progress", "none"};
        a.insert(a.end(), extra.begin(), extra.end());
        return test::run_cli(a);
    };
    auto check = [&] {
        return test::run_cli({"check", pattern, "--frames", "0-5", "--scene", scene.string()});
    };
    ASSERT_EQ(render({}).exit_code, 0);
    auto c = check();
    EXPECT_EQ(c.exit_code, 0) << c.out << c.err;

    // Another thread count and another chunking re-render nothing.
    auto r = render({"--threads", "1"});
    EXPECT_EQ(count(r.out, "Skipped:"), 6) << r.out;
    r = render({"--chunk-size", "4", "--chunk-index", "1"});
    EXPECT_EQ(count(r.out, "Skipped:"), 2) << r.out;

    // Truncated to 2000 bytes, to half, garbage in the pixel data, a missing PNG.
    auto cut = [](const fs::path& p, std::uintmax_t n) { fs::resize_file(p, n); };
    cut(dir / "f.0001.exr", 2000);
    cut(dir / "f.0002.exr", fs::file_size(dir / "f.0002.exr") / 2);
    {
        std::fstream f(dir / "f.0003.exr", std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(static_cast<std::streamoff>(fs::file_size(dir / "f.0003.exr") - 300));
        f.write("garbage garbage garbage garbage garbage", 39);
    }
    fs::remove(dir / "f.0004.png");
    c = check();
    EXPECT_EQ(c.exit_code, 3) << c.out << c.err;
    EXPECT_NE(c.out.find("m:[4]"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("t:[1-3]"), std::string::npos) << c.out;
    r = render({});
    EXPECT_EQ(count(r.out, "Skipped:"), 2) << r.out;  // frames 0 and 5 only
    c = check();
    EXPECT_EQ(c.exit_code, 0) << c.out << c.err;

    // The motion file's content changes: every frame is stale, and is redone.
    {
        std::ofstream(dir / "m.bvh", std::ios::trunc)
            << std::ifstream(test::source_dir() / "motions" / "happy.bvh").rdbuf();
    }
    c = test::run_cli(
        {"check", pattern, "--frames", "0-5", "--scene", scene.string(), "--format", "json"});
    EXPECT_EQ(c.exit_code, 3);
    EXPECT_NE(c.out.find("\"stale\": \"0-5\""), std::string::npos) << c.out;
    r = render({});
    EXPECT_EQ(count(r.out, "Skipped:"), 0) << r.out;
    EXPECT_EQ(check().exit_code, 0);
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(CheckCli, RenderedFilesAreByteIdenticalAcrossThreadsAndRuns) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = tree_scene(dir);
    auto bytes = [](const fs::path& p) {
        std::ifstream f(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    };
    for (const char* t : {"1", "2", "4"})
        ASSERT_EQ(
            test::run_cli({"render", scene.string(), "--frames", "3", "--threads", t, "-o",
                           (dir / (std::string("t") + t + ".exr")).string(), "--progress", "none"})
                .exit_code,
            0);
    EXPECT_EQ(bytes(dir / "t1.exr"), bytes(dir / "t2.exr"));
    EXPECT_EQ(bytes(dir / "t1.exr"), bytes(dir / "t4.exr"));
    EXPECT_EQ(bytes(dir / "t1.png"), bytes(dir / "t4.png"));
}

TEST(CheckCli, BadOutputsFailBeforeTheSimulation) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = tree_scene(dir);
    auto r = test::run_cli({"render", scene.string(), "-o", (dir / "x.jpg").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("expected .exr"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("simulating"), std::string::npos) << r.err;
    std::ofstream(dir / "file") << "x";
    r = test::run_cli({"render", scene.string(), "-o", (dir / "file" / "x.exr").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.find("simulating"), std::string::npos) << r.err;
}

// A full disk: a small tmpfs (needs root and mount; skipped where not allowed). The frame does
// not fit: exit 2 with the system's reason, nothing at the final path, no temporary left.
TEST(CheckCli, FullDiskIsExit2AndLeavesNoFrame) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = tree_scene(dir);
    const fs::path small = dir / "small";
    fs::create_directories(small);
    if (std::system(
            ("mount -t tmpfs -o size=16k tmpfs '" + small.string() + "' 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root and mount permission)";
    const auto r = test::run_cli({"render", scene.string(), "--frames", "3", "--res", "320x180",
                                  "-o", (small / "f.exr").string(), "--progress", "none"});
    std::size_t left = 0;
    for (const auto& e : fs::directory_iterator(small)) ++left, (void)e;
    std::system(("umount '" + small.string() + "'").c_str());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_EQ(left, 0u) << "no frame and no temporary on the full disk";
}

// analyze --plot on a full disk: gnuplot exits 0 when cairo cannot write, so the figures are
// checked (PNG IEND, PDF %%EOF) before any is renamed: exit 2, no figure at a final name.
TEST(CheckCli, FullDiskPlotsAreExit2AndLeaveNoFigure) {
    const fs::path dir = test::temp_dir();
    ASSERT_EQ(test::run_cli(
                  {"synth", "--emotion", "happy", "--seconds", "1", "-o", (dir / "m.bvh").string()})
                  .exit_code,
              0);
    const fs::path small = dir / "small";
    fs::create_directories(small);
    if (std::system(
            ("mount -t tmpfs -o size=200k tmpfs '" + small.string() + "' 2>/dev/null").c_str()) !=
        0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root and mount permission)";
    const auto r =
        test::run_cli({"analyze", (dir / "m.bvh").string(), "-o", small.string(), "--plot"});
    std::size_t figures = 0;
    if (fs::exists(small / "plots"))
        for (const auto& e : fs::directory_iterator(small / "plots")) {
            const std::string n = e.path().filename().string();
            if (n.find(".tmp") == std::string::npos &&
                (e.path().extension() == ".png" || e.path().extension() == ".pdf"))
                ++figures;
        }
    std::size_t temporaries = 0;
    for (const auto& e : fs::recursive_directory_iterator(small))
        if (e.path().filename().string().find(".tmp") != std::string::npos) ++temporaries;
    std::system(("umount '" + small.string() + "'").c_str());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(figures, 0u) << "no figure at a final name on the full disk";
    EXPECT_EQ(temporaries, 0u);
}

}  // namespace
}  // namespace iamatree
