// render.film = "transparent" (the shadow catcher, render/path/shadow_catcher.h) and
// render.crop: what each pixel of the film holds, against the opaque full render.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render/path/renderer.h"
#include "render/render_fixtures.h"
#include "scene/camera_projection.h"

namespace iamatree::render {
namespace {

// A tree on a grey ground under a gradient sky, the sun behind it (from +Y, 45° up) so its
// shadow falls towards the camera; the camera sees sky above the horizon and ground below.
scene::Scene sunlit_tree(int w = 64, int h = 48, int spp = 32) {
    scene::Scene s = test::base_scene(w, h, spp);
    s.camera.position = {0.0, -4.0, 1.6};
    s.camera.look_at = {0.0, 0.0, 0.6};
    s.ground.enabled = true;
    s.ground.size = 100.0;
    s.sun.enabled = true;
    s.sun.direction = glm::normalize(Vec3(0.0, 1.0, 1.0));
    s.sun.irradiance = {3.0, 3.0, 3.0};
    s.sky.type = scene::SkyType::Gradient;
    s.materials.push_back(test::material("ground", {0.4, 0.4, 0.4}));
    s.materials.push_back(test::material("bark", {0.3, 0.2, 0.1}));
    scene::Material leaf = test::material("leaf", {0.3, 0.5, 0.1});
    leaf.geometry_thin_walled = true;
    s.materials.push_back(leaf);
    return s;
}

// The film pixel a world point projects to (row 0 at the top).
std::size_t pixel_of(const scene::Scene& s, const image::Film& f, Vec3f p) {
    const Vec4f ndc =
        scene::world_to_ndc(s.camera, s.render.width, s.render.height) * Vec4f(p, 1.0f);
    const float x = (ndc.x / ndc.w + 1.0f) * 0.5f * static_cast<float>(f.width);
    const float y = (1.0f - ndc.y / ndc.w) * 0.5f * static_cast<float>(f.height);
    EXPECT_TRUE(x >= 0.0f && x < static_cast<float>(f.width) && y >= 0.0f &&
                y < static_cast<float>(f.height));
    return f.index(static_cast<int>(x), static_cast<int>(y));
}

TEST(FilmMode, TransparentFilmAlphaAndShadowCatcher) {
    const scene::FrameGeometry g = test::small_tree(300);
    scene::Scene opaque = sunlit_tree(), transparent = opaque;
    transparent.render.film = scene::FilmMode::Transparent;
    image::Film fo, ft;
    PathRenderer(opaque).render(g, 1, fo);
    PathRenderer(transparent).render(g, 1, ft);

    // Open sky (the top row): nothing, alpha 0, black.
    for (int x = 0; x < ft.width; ++x) {
        EXPECT_EQ(ft.beauty[ft.index(x, 0)].a, 0.0f);
        EXPECT_EQ(ft.beauty[ft.index(x, 0)].r, 0.0f);
    }
    // The trunk: every sample hits the tree, alpha 1, and the paths are the opaque film's own.
    int full = 0;
    for (std::size_t i = 0; i < ft.pixel_count(); ++i) {
        if (ft.beauty[i].a != 1.0f) continue;
        ++full;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(ft.beauty[i][c], fo.beauty[i][c]) << i;
        EXPECT_EQ(fo.beauty[i].a, 1.0f);
    }
    EXPECT_GT(full, 10);
    const std::size_t trunk = pixel_of(opaque, ft, {0.0f, 0.0f, 0.5f});
    EXPECT_EQ(ft.beauty[trunk].a, 1.0f);
    // The crown's shadow on the ground (sun from +Y at 45°: the crown at z≈1.4 casts it ≈1.4 m
    // towards -Y): black, alpha well inside (0, 1).
    const std::size_t shadow = pixel_of(opaque, ft, {0.0f, -1.45f, 0.0f});
    EXPECT_GT(ft.beauty[shadow].a, 0.15f);
    EXPECT_LT(ft.beauty[shadow].a, 1.0f);
    EXPECT_EQ(ft.beauty[shadow].r, 0.0f);
    EXPECT_EQ(ft.albedo[shadow], Vec3f(0.0f));  // the ground is not in the AOVs either
    // Open ground well to the side of the shadow: almost no occlusion (the tree hides a sliver
    // of sky near the horizon only).
    const std::size_t open = pixel_of(opaque, ft, {1.3f, -0.5f, 0.0f});
    EXPECT_LT(ft.beauty[open].a, 0.05f);
    std::printf("alpha: shadow %.3f, open ground %.4f\n", ft.beauty[shadow].a, ft.beauty[open].a);
    // Composited over white (premultiplied "over"): the open ground stays white, the shadow is
    // grey, darker than the open ground.
    auto over_white = [&](std::size_t i) { return ft.beauty[i].g + (1.0f - ft.beauty[i].a); };
    EXPECT_GT(over_white(open), 0.95f);
    EXPECT_LT(over_white(shadow), over_white(open) - 0.1f);
    // The opaque film's A is coverage: 1 on the ground too.
    EXPECT_EQ(fo.beauty[shadow].a, 1.0f);
    EXPECT_EQ(fo.beauty[open].a, 1.0f);
}

TEST(FilmMode, TransparentFilmWithoutTreesIsEmpty) {
    scene::Scene s = sunlit_tree(24, 16, 8);
    s.render.film = scene::FilmMode::Transparent;
    image::Film f;
    PathRenderer(s).render(scene::FrameGeometry{}, 1, f);
    for (const Vec4f& p : f.beauty) {
        EXPECT_EQ(p.a, 0.0f);  // no occluder: the catcher's alpha is exactly 0, without noise
        EXPECT_EQ(p.r, 0.0f);
    }
}

// A crop window renders exactly the pixels of the full render (same camera rays and random
// streams), as a smaller film placed in the full image.
TEST(FilmMode, CropIsBitIdenticalToTheFullRender) {
    const scene::FrameGeometry g = test::small_tree(300);
    for (const scene::FilmMode mode : {scene::FilmMode::Opaque, scene::FilmMode::Transparent}) {
        scene::Scene full = sunlit_tree(64, 48, 8);
        full.render.film = mode;
        scene::Scene cropped = full;
        cropped.render.crop = {0.3, 0.71, 0.1, 0.85};
        image::Film ff, fc;
        PathRenderer(full).render(g, 2, ff);
        PathRenderer(cropped).render(g, 2, fc);
        // pbrt's rule: x from ceil(0.3·64) = 20 to ceil(0.71·64) = 46, y from 5 to 41.
        EXPECT_EQ(fc.width, 26);
        EXPECT_EQ(fc.height, 36);
        EXPECT_EQ(fc.origin_x, 20);
        EXPECT_EQ(fc.origin_y, 5);
        EXPECT_EQ(fc.full_width, 64);
        EXPECT_EQ(fc.full_height, 48);
        EXPECT_TRUE(fc.cropped());
        for (int y = 0; y < fc.height; ++y)
            for (int x = 0; x < fc.width; ++x) {
                const std::size_t c = fc.index(x, y), f = ff.index(x + 20, y + 5);
                for (int k = 0; k < 4; ++k)
                    ASSERT_EQ(fc.beauty[c][k], ff.beauty[f][k]) << x << "," << y;
                ASSERT_EQ(fc.albedo[c], ff.albedo[f]);
                ASSERT_EQ(fc.normal[c], ff.normal[f]);
                ASSERT_EQ(fc.depth[c], ff.depth[f]);
                ASSERT_EQ(fc.sample_count[c], ff.sample_count[f]);
            }
    }
}

TEST(FilmMode, CropPixelsFollowPbrt) {
    const scene::PixelWindow w = scene::crop_pixels({0.25, 0.75, 0.0, 0.5}, 100, 50);
    EXPECT_EQ(w.x0, 25);
    EXPECT_EQ(w.x1, 75);
    EXPECT_EQ(w.y0, 0);
    EXPECT_EQ(w.y1, 25);
    const scene::PixelWindow thin = scene::crop_pixels({0.501, 0.502, 0.0, 1.0}, 100, 10);
    EXPECT_EQ(thin.width(), 1);  // thinner than a pixel: the pixel it touches
    EXPECT_EQ(scene::crop_pixels({}, 7, 5).width(), 7);
}

}  // namespace
}  // namespace iamatree::render
