// `iamatree clip` against the real ffmpeg/ffprobe (skipped with a message where they are absent).
#include <gtest/gtest.h>

#include <filesystem>

#include "app/farm_test_util.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

bool have_ffmpeg() {
    return !test::shell_output("command -v ffmpeg && command -v ffprobe").empty();
}

#define REQUIRE_FFMPEG() \
    if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed (tools/install-deps.sh)"

std::string probe(const fs::path& clip) {
    return test::shell_output(
        "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
        "stream=nb_read_frames,codec_name,profile,pix_fmt,color_space,color_primaries,color_"
        "transfer,color_range,r_frame_rate -of default=nw=1 '" +
        clip.string() + "'");
}

// Five rendered frames (EXR + PNG) of the sky scene under dir/f.####.exr.
fs::path render_frames(const fs::path& dir, const std::string& frames = "0-4") {
    const fs::path scene = test::write_sky_scene(dir);
    const auto r = test::run_cli({"render", scene.string(), "--frames", frames, "-o",
                                  (dir / "f.####.exr").string(), "--progress", "none"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return scene;
}

// PSNR (dB, all planes) of clip b against clip a, from ffmpeg's psnr filter.
double psnr(const fs::path& a, const fs::path& b) {
    const std::string log = test::shell_output("ffmpeg -i '" + a.string() + "' -i '" + b.string() +
                                               "' -lavfi psnr -f null - 2>&1");
    const auto at = log.find("average:");
    if (at == std::string::npos) return 0.0;
    const std::string value = log.substr(at + 8, log.find(' ', at) - at - 8);
    return value == "inf" ? 1e9 : std::atof(value.c_str());
}

TEST(ClipCli, H264IsYuv420pTaggedBt709WithEveryFrame) {
    REQUIRE_FFMPEG();
    const fs::path dir = test::temp_dir();
    const fs::path scene = render_frames(dir);
    const fs::path clip = dir / "clip.mp4";
    const auto r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0-4", "-o",
                                  clip.string(), "--scene", scene.string(), "--progress", "lines"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const std::string p = probe(clip);
    EXPECT_NE(p.find("codec_name=h264"), std::string::npos) << p;
    EXPECT_NE(p.find("nb_read_frames=5"), std::string::npos) << p;
    EXPECT_NE(p.find("pix_fmt=yuv420p"), std::string::npos) << p;
    EXPECT_NE(p.find("color_range=tv"), std::string::npos) << p;
    EXPECT_NE(p.find("color_space=bt709"), std::string::npos) << p;
    EXPECT_NE(p.find("color_primaries=bt709"), std::string::npos) << p;
    EXPECT_NE(p.find("color_transfer=bt709"), std::string::npos) << p;
    EXPECT_NE(p.find("r_frame_rate=12/1"), std::string::npos) << "fps from --scene: " << p;
    EXPECT_NE(r.out.find("Clip Frame 5/5"), std::string::npos) << r.out;
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(ClipCli, FromExrsGivesThePngsPixels) {
    REQUIRE_FFMPEG();
    const fs::path dir = test::temp_dir();
    render_frames(dir);
    ASSERT_EQ(test::run_cli({"clip", (dir / "f.####.png").string(), "--frames", "0-4", "-o",
                             (dir / "png.mp4").string(), "--progress", "none"})
                  .exit_code,
              0);
    for (int f = 0; f <= 4; ++f) fs::remove(dir / ("f.000" + std::to_string(f) + ".png"));
    const auto r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0-4", "-o",
                                  (dir / "exr.mp4").string(), "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Not bit-identical: the EXR stores the beauty as half floats, the PNG was made from the
    // float film, so a few pixels differ by one code value. A wrong view transform (sRGB instead
    // of filmic, linear) costs far more than 45 dB.
    EXPECT_GT(psnr(dir / "png.mp4", dir / "exr.mp4"), 45.0)
        << "the EXR path must apply the PNG's view transform and quantisation";
}

TEST(ClipCli, ProResHqAnd4444) {
    REQUIRE_FFMPEG();
    const fs::path dir = test::temp_dir();
    render_frames(dir, "0-2");
    auto r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0-2", "-o",
                            (dir / "hq.mov").string(), "--codec", "prores", "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string p = probe(dir / "hq.mov");
    EXPECT_NE(p.find("codec_name=prores"), std::string::npos) << p;
    EXPECT_NE(p.find("profile=HQ"), std::string::npos) << p;
    EXPECT_NE(p.find("pix_fmt=yuv422p10le"), std::string::npos) << p;
    EXPECT_NE(p.find("nb_read_frames=3"), std::string::npos) << p;
    EXPECT_NE(p.find("color_primaries=bt709"), std::string::npos) << p;
    r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0-2", "-o",
                       (dir / "alpha.mov").string(), "--codec", "prores4444", "--progress",
                       "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    p = probe(dir / "alpha.mov");
    EXPECT_NE(p.find("profile=4444"), std::string::npos) << p;
    EXPECT_NE(p.find("pix_fmt=yuva444p"), std::string::npos) << "alpha kept: " << p;
    EXPECT_NE(p.find("color_space=bt709"), std::string::npos) << p;
    EXPECT_NE(p.find("nb_read_frames=3"), std::string::npos) << p;
}

TEST(ClipCli, RefusesGapsUnlessAllowed) {
    REQUIRE_FFMPEG();
    const fs::path dir = test::temp_dir();
    render_frames(dir);
    fs::remove(dir / "f.0002.exr");
    fs::remove(dir / "f.0002.png");
    const fs::path clip = dir / "clip.mp4";
    auto r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0-4", "-o",
                            clip.string(), "--progress", "none"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("1 frame(s) missing: 2"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(clip));
    r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0-4", "-o",
                       clip.string(), "--allow-gaps", "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(probe(clip).find("nb_read_frames=4"), std::string::npos);
}

TEST(ClipCli, FfmpegAbsentIsExit2BeforeAnyWork) {
    const fs::path dir = test::temp_dir();
    const fs::path empty_bin = dir / "bin";
    fs::create_directories(empty_bin);
    const test::ScopedEnv path("PATH", empty_bin.string());
    const auto r = test::run_cli({"clip", (dir / "none.####.exr").string(), "--frames", "0-4", "-o",
                                  (dir / "clip.mp4").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("ffmpeg not found on PATH"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "clip.mp4"));
}

TEST(ClipCli, BadContainerOrCodecIsExit2) {
    REQUIRE_FFMPEG();
    const fs::path dir = test::temp_dir();
    render_frames(dir, "0");
    auto r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0", "-o",
                            (dir / "clip.mp4").string(), "--codec", "prores"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(".mov"), std::string::npos) << r.err;
    r = test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0", "-o",
                       (dir / "clip.avi").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("expected .mp4"), std::string::npos) << r.err;
}

// A full disk: a 64 KiB tmpfs (needs root and mount; skipped where not allowed). ffmpeg fails,
// iamatree exits 2 with its message and nothing is left at the final path or as a temporary.
TEST(ClipCli, FullDiskIsExit2AndLeavesNoFile) {
    REQUIRE_FFMPEG();
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_sky_scene(dir, 320, 240, 1);
    ASSERT_EQ(test::run_cli({"render", scene.string(), "--frames", "0-5", "-o",
                             (dir / "f.####.exr").string(), "--progress", "none"})
                  .exit_code,
              0);
    const fs::path small = dir / "small";
    fs::create_directories(small);
    if (std::system(
            ("mount -t tmpfs -o size=64k tmpfs '" + small.string() + "' 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root and mount permission)";
    const auto r =
        test::run_cli({"clip", (dir / "f.####.exr").string(), "--frames", "0-5", "-o",
                       (small / "clip.mov").string(), "--codec", "prores", "--progress", "none"});
    std::size_t left = 0;
    for (const auto& e : fs::directory_iterator(small)) ++left, (void)e;
    std::system(("umount '" + small.string() + "'").c_str());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("ffmpeg failed"), std::string::npos) << r.err;
    EXPECT_EQ(left, 0u) << "no clip and no temporary on the full disk";
}

}  // namespace
}  // namespace iamatree
