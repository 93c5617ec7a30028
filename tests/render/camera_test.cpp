// Pinhole and thin-lens camera rays.
#include "render/path/camera.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace iamatree::render {
namespace {

scene::Camera desc() {
    scene::Camera c;
    c.position = {1.0, -5.0, 1.5};
    c.look_at = {1.0, 0.0, 1.5};
    c.up = {0.0, 0.0, 1.0};
    c.fov_deg = 60.0;
    return c;
}

TEST(Camera, PinholeCentreAndEdges) {
    const Camera cam(desc(), 200, 100);
    const CameraRay mid = cam.generate({100.0f, 50.0f}, {0.5f, 0.5f});
    EXPECT_NEAR(mid.direction.y, 1.0f, 1e-6f);
    // Top edge centre: 30° above the axis (vertical fov 60°); image y grows downwards.
    const CameraRay top = cam.generate({100.0f, 0.0f}, {0.5f, 0.5f});
    EXPECT_NEAR(std::atan2(top.direction.z, top.direction.y), glm::radians(30.0f), 1e-5f);
    const CameraRay right = cam.generate({200.0f, 50.0f}, {0.5f, 0.5f});
    EXPECT_GT(right.direction.x, 0.0f);
    // worldToCamera maps the look-at point onto -Z.
    const Vec4f p = cam.world_to_camera() * Vec4f(1.0f, 0.0f, 1.5f, 1.0f);
    EXPECT_NEAR(p.z, -5.0f, 1e-5f);
    EXPECT_NEAR(p.x, 0.0f, 1e-5f);
}

TEST(Camera, FourRaysAtOnceAreTheRaysOneByOne) {
    for (double aperture : {0.0, 0.1}) {  // pinhole (SSE2 lanes), thin lens (one by one)
        scene::Camera d = desc();
        d.aperture_radius = aperture;
        const Camera cam(d, 640, 480);
        for (int i = 0; i < 400; i += 4) {
            float fx[4], fy[4];
            Vec2f lens[4];
            for (int j = 0; j < 4; ++j) {
                fx[j] = 0.37f + 1.61f * static_cast<float>(i + j);
                fy[j] = 479.9f - 1.19f * static_cast<float>(i + j);
                lens[j] = {0.01f * static_cast<float>(j + 1), 0.7f};
            }
            Vec3f org[4], dir[4];
            cam.generate4(fx, fy, lens, org, dir);
            for (int j = 0; j < 4; ++j) {
                const CameraRay r = cam.generate({fx[j], fy[j]}, lens[j]);
                for (int c = 0; c < 3; ++c) {
                    ASSERT_EQ(org[j][c], r.origin[c]) << i + j;
                    ASSERT_EQ(dir[j][c], r.direction[c]) << i + j;
                }
            }
        }
    }
}

TEST(Camera, ThinLensRaysMeetOnTheFocalPlane) {
    scene::Camera d = desc();
    d.aperture_radius = 0.1;
    d.focus_distance = 3.0;
    const Camera cam(d, 200, 100);
    const Vec2f px(130.0f, 20.0f);
    const CameraRay a = cam.generate(px, {0.1f, 0.2f}), b = cam.generate(px, {0.9f, 0.7f});
    EXPECT_GT(glm::length(a.origin - b.origin), 0.01f);
    // Both reach the same point at 3 m along the view axis (+Y here).
    const Vec3f pa = a.origin + a.direction * ((-2.0f - a.origin.y) / a.direction.y);
    const Vec3f pb = b.origin + b.direction * ((-2.0f - b.origin.y) / b.direction.y);
    EXPECT_NEAR(glm::length(pa - pb), 0.0f, 1e-4f);
}

TEST(Camera, DegenerateCamerasAreInputErrors) {
    scene::Camera d = desc();
    d.look_at = d.position;
    EXPECT_THROW(Camera(d, 10, 10), Error);
    d = desc();
    d.up = {0.0, 1.0, 0.0};
    EXPECT_THROW(Camera(d, 10, 10), Error);
}

}  // namespace
}  // namespace iamatree::render
