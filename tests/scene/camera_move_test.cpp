// [camera] keys, framing and shots: the interpolation (through the keys, C1, holds outside) and
// the reader's located errors (suite scene_camera).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "scene/camera_keys.h"
#include "scene/scene.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree::scene {
namespace {

// Keys at uneven times (0, 1, 3, 3.5 s), fov animated.
CameraKeys uneven_keys() {
    CameraKeys k;
    k.fov = true;
    const double times[] = {0.0, 1.0, 3.0, 3.5};
    const Vec3 positions[] = {{0, -6, 1}, {2, -5, 1.5}, {3, -2, 2}, {1, -4, 1}};
    const double fovs[] = {40, 30, 50, 35};
    for (int i = 0; i < 4; ++i) {
        CameraKey key;
        key.time_s = times[i];
        key.position = positions[i];
        key.look_at = Vec3(0, 0, 1) + 0.1 * static_cast<double>(i);
        key.fov_deg = fovs[i];
        k.keys.push_back(key);
    }
    return k;
}

TEST(CameraKeys, PassesThroughEveryKeyAtItsTime) {
    const CameraKeys k = uneven_keys();
    for (const CameraKey& key : k.keys) {
        const Camera c = camera_at_time(Camera{}, k, key.time_s);
        EXPECT_NEAR(glm::length(c.position - key.position), 0.0, 1e-12) << key.time_s;
        EXPECT_NEAR(glm::length(c.look_at - key.look_at), 0.0, 1e-12) << key.time_s;
        EXPECT_NEAR(c.fov_deg, key.fov_deg, 1e-12) << key.time_s;
    }
}

TEST(CameraKeys, HoldsBeforeTheFirstAndAfterTheLastKey) {
    const CameraKeys k = uneven_keys();
    Camera base;
    base.aperture_radius = 0.02;  // not animated: the base value holds
    for (double t : {-5.0, -0.001}) {
        const Camera c = camera_at_time(base, k, t);
        EXPECT_EQ(c.position, k.keys.front().position);
        EXPECT_EQ(c.fov_deg, k.keys.front().fov_deg);
        EXPECT_EQ(c.aperture_radius, 0.02);
    }
    for (double t : {3.5001, 100.0}) {
        const Camera c = camera_at_time(base, k, t);
        EXPECT_EQ(c.position, k.keys.back().position);
        EXPECT_EQ(c.look_at, k.keys.back().look_at);
    }
    EXPECT_EQ(camera_at_time(base, CameraKeys{}, 2.0).position, base.position);  // no keys
}

// Velocity from both sides of every key (and at the holds' ends, where it must be 0) agrees:
// the path is C1. Between keys it is not linear (a real curve, not a polyline).
TEST(CameraKeys, IsC1SmoothAcrossKeysAndIntoTheHolds) {
    const CameraKeys k = uneven_keys();
    const double h = 1e-6;
    auto velocity = [&](double t0, double t1) {
        return (camera_at_time(Camera{}, k, t1).position -
                camera_at_time(Camera{}, k, t0).position) /
               (t1 - t0);
    };
    for (const CameraKey& key : k.keys) {
        const Vec3 left = velocity(key.time_s - h, key.time_s);
        const Vec3 right = velocity(key.time_s, key.time_s + h);
        EXPECT_NEAR(glm::length(left - right), 0.0, 1e-4) << "at " << key.time_s;
    }
    EXPECT_NEAR(glm::length(velocity(0.0, h)), 0.0, 1e-4);  // eases out of the first key
    EXPECT_NEAR(glm::length(velocity(3.5 - h, 3.5)), 0.0, 1e-4);
    const Vec3 mid = camera_at_time(Camera{}, k, 2.0).position;
    const Vec3 chord = 0.5 * (k.keys[1].position + k.keys[2].position);
    EXPECT_GT(glm::length(mid - chord), 1e-3);
}

// ------------------------------------------------------------------ the reader
// A placeholder motion beside the scene: [[performer]] tables only check that it exists.
fs::path write_scene(const std::string& text) {
    const fs::path dir = test::temp_dir();
    test::write_text(dir / "m.bvh", "HIERARCHY\n");
    return test::write_text(dir / "cam.toml", text);
}
std::string load_error(const std::string& text, const std::vector<std::string>& defines = {}) {
    try {
        load_scene(write_scene(text).string(), defines);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
        return e.what();
    }
    return "";
}

const char* kKeyed = R"([[performer]]
motion = "m.bvh"
[camera]
fov_deg = 35
[[camera.key]]
time = 0
position = [0, -6, 1]
look_at = [0, 0, 1]
[[camera.key]]
time = 2.0
position = [3, -5, 1.5]
look_at = [0, 0, 1.2]
[camera.shots.close]
position = [0, -2, 1]
look_at = [0, 0, 1]
fov_deg = 25
[camera.shots.wide]
frame = "all"
frame_margin = 0.1
)";

TEST(CameraSection, ReadsKeysAndShots) {
    const Scene s = load_scene(write_scene(kKeyed).string());
    ASSERT_EQ(s.camera_move.keys.keys.size(), 2u);
    EXPECT_FALSE(s.camera_move.keys.fov);
    EXPECT_EQ(s.camera_move.keys.keys[1].fov_deg, 35.0);  // the camera's fov holds
    EXPECT_EQ(s.camera.position, Vec3(0, -6, 1));         // the camera at time 0
    EXPECT_EQ(s.camera_move.shots, (std::vector<std::string>{"close", "wide"}));
    EXPECT_TRUE(s.camera_move.shot.empty());

    const Scene close = load_scene(write_scene(kKeyed).string(), {"camera.shot=close"});
    EXPECT_EQ(close.camera_move.shot, "close");
    EXPECT_TRUE(close.camera_move.keys.keys.empty());
    EXPECT_EQ(close.camera.fov_deg, 25.0);
    EXPECT_EQ(close.camera.position, Vec3(0, -2, 1));
    EXPECT_NE(close.hash, s.hash);  // another shot, other pixels
}

TEST(CameraSection, UnknownShotNamesTheChoices) {
    const std::string e = load_error(kKeyed, {"camera.shot=far"});
    EXPECT_NE(e.find("cam.toml: no camera shot \"far\" (expected one of: close, wide)"),
              std::string::npos)
        << e;
    EXPECT_NE(load_error("[camera]\nshot = \"x\"\n").find("no camera shot \"x\""),
              std::string::npos);
}

TEST(CameraSection, BadKeysAreLocatedErrors) {
    const std::string key0 =
        "[[camera.key]]\ntime = 1\nposition = [0, -6, 1]\nlook_at = [0, 0, 1]\n";
    // out of order (line 6 holds the second key's time)
    EXPECT_NE(load_error(key0 + "[[camera.key]]\ntime = 0.5\nposition = [1, -6, 1]\n"
                                "look_at = [0, 0, 1]\n")
                  .find("cam.toml:6: 'camera.key[1].time': key at 0.5 s is not after the previous "
                        "key (1 s)"),
              std::string::npos);
    EXPECT_NE(load_error(key0 + "[[camera.key]]\ntime = 1\nposition = [1, -6, 1]\n"
                                "look_at = [0, 0, 1]\n")
                  .find("cam.toml:6:"),
              std::string::npos);  // duplicate time
    EXPECT_NE(
        load_error(key0 + "[[camera.key]]\ntime = 2\nlook_at = [0, 0, 1]\n").find("cam.toml:5:"),
        std::string::npos);  // missing position: the key's table
    EXPECT_NE(load_error("[[camera.key]]\ntime = 0\nposition = [0, -6, 1]\nlook_at = [0, 0, 1]\n"
                         "fov_deg = 30\n[[camera.key]]\ntime = 2\nposition = [1, -6, 1]\n"
                         "look_at = [0, 0, 1]\n")
                  .find("cam.toml:6: 'camera.key[1]': no fov_deg, but camera.key[0] has one"),
              std::string::npos);
    EXPECT_NE(load_error("[camera]\nposition = [0, -6, 1]\n" + key0).find("cam.toml:2:"),
              std::string::npos);  // position on a keyed camera
    const std::string typo = load_error(key0 + "tilt = 3\n");
    EXPECT_NE(typo.find("cam.toml:5:"), std::string::npos) << typo;
    EXPECT_NE(typo.find("'camera.key[0].tilt'"), std::string::npos) << typo;
    EXPECT_NE(load_error("[camera]\nframe = \"trees\"\n" + key0).find("not both"),
              std::string::npos);
}

TEST(CameraSection, FramingNamesWhatItFrames) {
    EXPECT_NE(load_error("[camera]\nframe = \"trees\"\n").find("cam.toml:2:"), std::string::npos);
    EXPECT_NE(load_error("[camera]\nframe = \"clouds\"\n").find("unknown value 'clouds'"),
              std::string::npos);
    EXPECT_NE(load_error("[camera]\nframe_margin = 0.1\n").find("only used with frame"),
              std::string::npos);
    EXPECT_NE(
        load_error("[camera.shots.a]\nframe = \"tree:oak\"\n").find("no [[tree]] named 'oak'"),
        std::string::npos);  // shots are checked even when not chosen
}

}  // namespace
}  // namespace iamatree::scene
