// `render --camera NAME` and a keyed camera end to end (suite app_camera): the frame's camera
// reaches the renderer, unknown shots are exit 2 with the expected names.
#include <gtest/gtest.h>

#include <filesystem>

#include "image/image_header.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

// Ground and sky only (no motion needed); the camera pans from the ground up to the horizon
// between 0 s and 1 s, and a still shot "still".
const char* kKeyedScene = R"(
[camera]
[[camera.key]]
time = 0.0
position = [0, -3, 1]
look_at = [0, 0, 0]
[[camera.key]]
time = 1.0
position = [0, -3, 1]
look_at = [0, 0, 1.5]
[camera.shots.still]
position = [0, -3, 1]
look_at = [0, 0, 0.5]
[render]
width = 32
height = 24
spp = 2
lock_seed = true
fps = 10
)";

std::string pixel_hash(const fs::path& exr) {
    const auto h = image::read_image_header(exr.string());
    EXPECT_TRUE(h) << exr;
    return h ? h->attribute("pixelHash") : "";
}

// Frames 0 and 10 (1 s apart) through the given shot; returns their pixel hashes.
std::pair<std::string, std::string> render_two(const fs::path& dir, const std::string& shot) {
    const fs::path scene = test::write_text(dir / "keyed.toml", kKeyedScene);
    std::vector<std::string> args = {"render",     scene.string(),
                                     "--frames",   "0,10",
                                     "-o",         (dir / shot / "k.####.exr").string(),
                                     "--progress", "none"};
    if (shot != "default") args.insert(args.end(), {"--camera", shot});
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
    return {pixel_hash(dir / shot / "k.0000.exr"), pixel_hash(dir / shot / "k.0010.exr")};
}

TEST(CameraCli, KeyedCameraMovesAndAStillShotDoesNot) {
    const fs::path dir = test::temp_dir();
    const auto keyed = render_two(dir, "default");
    ASSERT_FALSE(keyed.first.empty());
    EXPECT_NE(keyed.first, keyed.second);  // the camera moved between the frames
    const auto still = render_two(dir, "still");
    ASSERT_FALSE(still.first.empty());
    EXPECT_EQ(still.first, still.second);  // same camera, locked seed: the same pixels
    EXPECT_NE(still.first, keyed.first);
}

TEST(CameraCli, UnknownShotIsExit2WithTheChoices) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "keyed.toml", kKeyedScene);
    const auto r = test::run_cli(
        {"render", scene.string(), "--camera", "wide", "-o", (dir / "x.exr").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("iamatree: error: " + fs::absolute(scene).lexically_normal().string() +
                         ": no camera shot \"wide\" (expected one of: still)"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.exr"));
}

TEST(CameraCli, KeysOutOfOrderAreExit2AtTheirLine) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "order.toml",
                                            "[[camera.key]]\ntime = 2\nposition = [0, -3, 1]\n"
                                            "look_at = [0, 0, 1]\n[[camera.key]]\ntime = 1\n"
                                            "position = [1, -3, 1]\nlook_at = [0, 0, 1]\n");
    const auto r = test::run_cli({"render", scene.string(), "-o", (dir / "x.exr").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("order.toml:6: 'camera.key[1].time': key at 1 s is not after the "
                         "previous key (2 s)"),
              std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace iamatree
