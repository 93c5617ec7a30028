// Stick-figure performers (FrameGeometry::performers) in both renderers: each covers the pixels
// where the figure projects, with the performer's material, and the two silhouettes agree.
#include <gtest/gtest.h>

#include "raster_test_support.h"
#include "render/path/renderer.h"
#include "render/raster/renderer.h"
#include "render/render_fixtures.h"
#include "scene/camera_projection.h"

namespace iamatree {
namespace {

// A red figure alone: a spine, two arms and two legs (a hand-built frame, no motion file).
scene::Scene figure_scene() {
    scene::Scene s = test::base_scene(320, 240, 16);
    s.sun.enabled = true;
    s.sun.direction = glm::normalize(Vec3(-0.4, -0.6, 0.7));
    s.sky.type = scene::SkyType::Gradient;
    scene::PerformerSpec p;
    p.material = "red";
    s.performers.push_back(p);
    s.materials.push_back(test::material("red", {0.8, 0.05, 0.05}));
    return s;
}

scene::FrameGeometry figure() {
    const Vec3f pelvis(0.0f, 0.0f, 0.9f), neck(0.0f, 0.0f, 1.5f), head(0.0f, 0.0f, 1.75f);
    const Vec3f hands[2] = {{-0.6f, 0.0f, 1.2f}, {0.6f, 0.0f, 1.2f}};
    const Vec3f feet[2] = {{-0.25f, 0.0f, 0.1f}, {0.25f, 0.0f, 0.1f}};
    scene::PerformerGeometry p;
    const float r = 0.04f;
    p.bones = {{pelvis, neck, r},   {neck, head, r},      {neck, hands[0], r},
               {neck, hands[1], r}, {pelvis, feet[0], r}, {pelvis, feet[1], r}};
    for (const Vec3f& c : {pelvis, neck, head, hands[0], hands[1], feet[0], feet[1]})
        p.joints.push_back({c, 0.07f});
    scene::FrameGeometry g;
    g.performers.push_back(p);
    return g;
}

// The pixel a world point lands on.
std::size_t pixel_of(const scene::Scene& s, const Vec3f& p) {
    const Vec4f c = scene::world_to_ndc(s.camera, s.render.width, s.render.height) * Vec4f(p, 1.0f);
    const float x = (c.x / c.w + 1.0f) * 0.5f * static_cast<float>(s.render.width);
    const float y = (1.0f - c.y / c.w) * 0.5f * static_cast<float>(s.render.height);
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(s.render.width) +
           static_cast<std::size_t>(x);
}

void expect_figure_drawn(const scene::Scene& s, const scene::FrameGeometry& g,
                         const image::Film& film, const char* renderer) {
    for (const auto& j : g.performers[0].joints) {
        const Vec4f px = film.beauty[pixel_of(s, j.centre)];
        EXPECT_EQ(px.a, 1.0f) << renderer << ": joint at z = " << j.centre.z << " not covered";
        EXPECT_GT(px.r, 2.0f * px.g) << renderer << ": not the performer's red material";
    }
    // Between the bones (below the arms, beside the spine) there is only sky.
    EXPECT_EQ(film.beauty[pixel_of(s, {0.35f, 0.0f, 1.05f})].a, 0.0f) << renderer;
}

TEST(PerformerRender, BothRenderersDrawTheFigureWhereItProjects) {
    const scene::Scene s = figure_scene();
    const scene::FrameGeometry g = figure();
    image::Film path_film;
    render::PathRenderer(s).render(g, 0, path_film);
    expect_figure_drawn(s, g, path_film, "path");

    IAT_REQUIRE_GL(s);
    image::Film raster_film;
    render::RasterRenderer raster(s, render::raster_options(s.render));
    raster.render(g, 0, raster_film);
    expect_figure_drawn(s, g, raster_film, "raster");

    std::size_t covered = 0, disagree = 0;
    for (std::size_t i = 0; i < path_film.pixel_count(); ++i) {
        const bool p = path_film.beauty[i].a >= 0.5f, r = raster_film.beauty[i].a >= 0.5f;
        covered += p || r;
        disagree += p != r;
    }
    EXPECT_GT(covered, 1500u);
    // Edge pixels of ~7 px wide bones dominate what remains (coverage near 1/2 in both).
    EXPECT_LT(static_cast<double>(disagree) / static_cast<double>(covered), 0.05)
        << disagree << " of " << covered;
}

TEST(PerformerRender, AFrameWithoutPerformersIsUnchangedByTheirMaterials) {
    // The performer's material entry must not disturb a frame that draws none.
    scene::Scene with = figure_scene(), without = figure_scene();
    without.performers.clear();
    const scene::FrameGeometry g = test::small_tree(50);
    image::Film a, b;
    render::PathRenderer(with).render(g, 0, a);
    render::PathRenderer(without).render(g, 0, b);
    ASSERT_EQ(a.pixel_count(), b.pixel_count());
    for (std::size_t i = 0; i < a.pixel_count(); ++i) ASSERT_EQ(a.beauty[i], b.beauty[i]) << i;
}

}  // namespace
}  // namespace iamatree
