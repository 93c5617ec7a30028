// One camera for both renderers: a path-tracer camera ray through a pixel centre meets world
// points that scene::world_to_ndc (the raster's matrix, the EXR's worldToNDC) maps back onto
// that pixel centre; and a small leaf drawn by each renderer lands on the same pixels.
#include "scene/camera_projection.h"

#include <gtest/gtest.h>

#include "raster_test_support.h"
#include "render/path/camera.h"
#include "render/path/renderer.h"
#include "render/raster/renderer.h"
#include "render/render_fixtures.h"

namespace iamatree {
namespace {

Vec2f ndc_to_pixel(const Mat4f& to_ndc, const Vec3f& p, int w, int h) {
    const Vec4f c = to_ndc * Vec4f(p, 1.0f);
    const Vec2f ndc(c.x / c.w, c.y / c.w);
    return {0.5f * (ndc.x + 1.0f) * static_cast<float>(w),
            0.5f * (1.0f - ndc.y) * static_cast<float>(h)};
}

TEST(CameraProjection, PathRaysThroughPixelCentresProjectBackOntoThem) {
    scene::Camera cam;
    cam.position = {1.0, -6.0, 1.7};
    cam.look_at = {-0.4, 0.3, 0.9};
    cam.up = {0.1, 0.0, 1.0};
    cam.fov_deg = 37.0;
    const int w = 320, h = 180;
    const render::Camera path(cam, w, h);
    const Mat4f to_ndc = scene::world_to_ndc(cam, w, h);
    EXPECT_EQ(path.world_to_ndc(), to_ndc);
    EXPECT_EQ(path.world_to_camera(), scene::world_to_camera(cam));
    for (const Vec2f px : {Vec2f(0.5f, 0.5f), Vec2f(160.5f, 90.5f), Vec2f(319.5f, 179.5f),
                           Vec2f(12.5f, 170.5f), Vec2f(301.5f, 3.5f)}) {
        const render::CameraRay ray = path.generate(px, Vec2f(0.5f));
        for (const float t : {0.5f, 3.0f, 40.0f}) {
            const Vec2f back = ndc_to_pixel(to_ndc, ray.origin + t * ray.direction, w, h);
            EXPECT_NEAR(back.x, px.x, 2e-3f) << "t = " << t;
            EXPECT_NEAR(back.y, px.y, 2e-3f) << "t = " << t;
        }
    }
}

TEST(CameraProjection, InvalidCamerasAreInputErrors) {
    scene::Camera cam;
    cam.look_at = cam.position;
    EXPECT_THROW(scene::camera_frame(cam), Error);
    cam = {};
    cam.up = cam.look_at - cam.position;
    EXPECT_THROW(scene::world_to_ndc(cam, 4, 4), Error);
}

// Coverage-weighted centroid of the alpha channel, in pixels (pixel centres at +0.5).
Vec2f coverage_centroid(const image::Film& f) {
    double sx = 0.0, sy = 0.0, sw = 0.0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const double a = f.beauty[f.index(x, y)].a;
            sx += a * (x + 0.5);
            sy += a * (y + 0.5);
            sw += a;
        }
    return sw > 0.0 ? Vec2f(static_cast<float>(sx / sw), static_cast<float>(sy / sw)) : Vec2f(-1);
}

TEST(CameraProjection, OneLeafLandsOnTheSamePixelsInBothRenderers) {
    scene::Scene s = test::base_scene(320, 240, 32);
    s.camera.position = {0.3, -4.0, 1.4};
    s.camera.look_at = {0.0, 0.0, 1.0};
    IAT_REQUIRE_GL(s);
    scene::FrameGeometry g;
    scene::LeafGeometry leaf;
    leaf.position = {0.37f, 0.2f, 1.21f};
    leaf.size = 0.3f;
    leaf.velocity = {0.0f, 0.0f, 0.6f};  // rotated 0.6 rad about the view axis
    g.leaves.push_back(leaf);
    g.trees.resize(1);
    g.trees[0].trunk.r0 = g.trees[0].trunk.r1 = 0.0f;  // no visible trunk
    g.trees[0].trunk.p1 = g.trees[0].trunk.p0;

    image::Film path_film, raster_film;
    render::PathRenderer path(s);
    path.render(g, 0, path_film);
    render::RasterRenderer raster(s, render::raster_options(s.render));
    raster.render(g, 0, raster_film);

    const Vec2f expected =
        ndc_to_pixel(scene::world_to_ndc(s.camera, 320, 240), leaf.position, 320, 240);
    const Vec2f p = coverage_centroid(path_film), r = coverage_centroid(raster_film);
    // The outline's centroid is off the quad centre (it is wider below the middle), the same
    // in both: compare the renderers with each other tightly (the leaf is ~25 px wide; the
    // raster cuts the outline per pixel), the projection of the leaf centre loosely.
    EXPECT_NEAR(r.x, p.x, 0.15f);
    EXPECT_NEAR(r.y, p.y, 0.15f);
    EXPECT_NEAR(r.x, expected.x, 2.0f);
    EXPECT_NEAR(r.y, expected.y, 2.0f);
}

}  // namespace
}  // namespace iamatree
