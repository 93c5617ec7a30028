// Every input the CLI reads is refused at once (exit 2, "is a FIFO (expected a regular file)")
// when it is a FIFO, a device or a directory. A FIFO opened for reading blocks until a writer
// comes, so each run has a watchdog: a hang fails the test (timed_out) instead of the suite.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

constexpr double kWatchdogS = 5.0;  // the bound: "exit 2 in under 5 s"

fs::path make_fifo(const fs::path& p) {
    EXPECT_EQ(::mkfifo(p.c_str(), 0644), 0) << p << ": " << std::strerror(errno);
    return p;
}

fs::path demo_motion() { return test::source_dir() / "motions" / "happy.bvh"; }

// One tree on the demo motion, `extra` appended inside [[tree]] or after it.
std::string scene_text(const std::string& motion, const std::string& tree_extra,
                       const std::string& tail = "") {
    return "[[tree]]\nname = \"t\"\nmotion = \"" + motion + "\"\n" + tree_extra +
           "[camera]\nposition = [0, -5, 1.2]\nlook_at = [0, 0, 1]\n"
           "[render]\nwidth = 16\nheight = 12\nspp = 1\nframes = \"1\"\n" +
           tail;
}

fs::path write(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
    return p;
}

// The run ended by itself, with exit 2 and the regular-file message naming `file`.
void expect_refused(const test::CliResult& r, const fs::path& file,
                    const std::string& kind = "a FIFO") {
    ASSERT_FALSE(r.timed_out) << "hung on " << file;
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is " + kind + " (expected a regular file)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("iamatree: error: ", 0), 0u) << r.err;
}

TEST(InputFilesCli, FifoMotionIsRefused) {
    const fs::path dir = test::temp_dir();
    const fs::path bvh = make_fifo(dir / "take.bvh");
    expect_refused(test::run_cli({"info", bvh.string()}, kWatchdogS), bvh);
    expect_refused(test::run_cli({"analyze", bvh.string()}, kWatchdogS), bvh);
    const fs::path c3d = make_fifo(dir / "take.c3d");
    expect_refused(test::run_cli({"info", c3d.string()}, kWatchdogS), c3d);
}

TEST(InputFilesCli, FifoSceneIsRefused) {
    const fs::path scene = make_fifo(test::temp_dir() / "scene.toml");
    expect_refused(test::run_cli({"simulate", scene.string()}, kWatchdogS), scene);
    expect_refused(test::run_cli({"render", scene.string()}, kWatchdogS), scene);
}

TEST(InputFilesCli, FifoNamedByASceneIsRefused) {
    const fs::path dir = test::temp_dir();
    const fs::path fifo = make_fifo(dir / "fifo");
    const std::string motion = demo_motion().string();
    // The motion, the mapping and the palette of a tree; the sky's environment map.
    const auto motion_scene = write(dir / "m.toml", scene_text(fifo.string(), ""));
    expect_refused(test::run_cli({"simulate", motion_scene.string()}, kWatchdogS), fifo);
    const auto mapping_scene =
        write(dir / "map.toml", scene_text(motion, "mapping = \"" + fifo.string() + "\"\n"));
    expect_refused(test::run_cli({"simulate", mapping_scene.string()}, kWatchdogS), fifo);
    const auto palette_scene =
        write(dir / "pal.toml", scene_text(motion, "palette = \"" + fifo.string() + "\"\n"));
    expect_refused(test::run_cli({"simulate", palette_scene.string()}, kWatchdogS), fifo);
    const auto env_scene =
        write(dir / "env.toml",
              scene_text(motion, "", "[sky]\ntype = \"environment\"\nenvironment = \"fifo\"\n"));
    expect_refused(
        test::run_cli({"render", env_scene.string(), "-o", (dir / "o.exr").string()}, kWatchdogS),
        fifo);
}

TEST(InputFilesCli, FifoCacheAndCalibrationAreRefused) {
    const fs::path dir = test::temp_dir();
    const fs::path cache = make_fifo(dir / "scene.cache");
    const auto scene = write(dir / "s.toml", scene_text(demo_motion().string(), ""));
    expect_refused(test::run_cli({"render", scene.string(), "--cache", cache.string(), "-o",
                                  (dir / "o.exr").string()},
                                 kWatchdogS),
                   cache);
    const fs::path calib = make_fifo(dir / "calib.json");
    const auto cal_scene =
        write(dir / "c.toml",
              scene_text(demo_motion().string(), "calibration = \"" + calib.string() + "\"\n"));
    expect_refused(test::run_cli({"simulate", cal_scene.string()}, kWatchdogS), calib);
}

TEST(InputFilesCli, DirectoryAndDeviceAreRefused) {
    const fs::path dir = test::temp_dir();
    expect_refused(test::run_cli({"info", dir.string()}, kWatchdogS), dir, "a directory");
    expect_refused(test::run_cli({"info", "/dev/zero"}, kWatchdogS), "/dev/zero",
                   "a character device");
    expect_refused(test::run_cli({"simulate", "/dev/zero"}, kWatchdogS), "/dev/zero",
                   "a character device");
}

}  // namespace
}  // namespace iamatree
