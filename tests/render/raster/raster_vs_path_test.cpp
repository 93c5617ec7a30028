// The raster renderer against the path tracer on the same small scene: silhouettes (coverage)
// agree, the AOVs are consistent, and the metadata carries the shared camera matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "raster_test_support.h"
#include "render/path/renderer.h"
#include "render/raster/renderer.h"
#include "render/render_fixtures.h"
#include "scene/camera_projection.h"
#include "support/test_support.h"

namespace iamatree {
namespace {

scene::Scene lit_scene() {
    scene::Scene s = test::base_scene(160, 120, 32);
    s.sun.enabled = true;
    s.sun.direction = glm::normalize(Vec3(-0.4, -0.6, 0.7));
    s.sky.type = scene::SkyType::Gradient;
    return s;
}

// Fraction of the covered pixels (coverage >= 1/2 in either) where the two disagree.
double silhouette_disagreement(const scene::Scene& s, const scene::FrameGeometry& g) {
    image::Film path_film, raster_film;
    render::PathRenderer(s).render(g, 0, path_film);
    render::RasterRenderer raster(s, render::raster_options(s.render));
    raster.render(g, 0, raster_film);
    EXPECT_EQ(raster_film.width, path_film.width);
    EXPECT_EQ(raster_film.height, path_film.height);
    std::size_t covered = 0, disagree = 0;
    for (std::size_t i = 0; i < path_film.pixel_count(); ++i) {
        const bool p = path_film.beauty[i].a >= 0.5f, r = raster_film.beauty[i].a >= 0.5f;
        covered += p || r;
        disagree += p != r;
    }
    EXPECT_GT(covered, 1000u);  // the tree fills a good part of the frame
    return covered ? static_cast<double>(disagree) / static_cast<double>(covered) : 1.0;
}

TEST(RasterVsPath, SilhouettesAgree) {
    const scene::Scene s = lit_scene();
    IAT_REQUIRE_GL(s);
    EXPECT_LT(silhouette_disagreement(s, test::small_tree(300)), 0.04);
}

TEST(RasterVsPath, MaskedLeafSilhouettesAgree) {
    scene::Scene s = lit_scene();
    const auto mask = test::source_dir() / "materials/leaf_mask.png";
    if (!std::filesystem::exists(mask)) GTEST_SKIP() << "materials/leaf_mask.png not found";
    IAT_REQUIRE_GL(s);
    scene::Material leaf = test::material("leaf", {0.2, 0.4, 0.1});
    leaf.geometry_thin_walled = true;
    leaf.opacity_mask = mask.string();
    s.materials.push_back(leaf);
    scene::FrameGeometry g = test::small_tree(300);
    for (auto& l : g.leaves) l.size = 0.15f;  // larger leaves: the mask's shape matters
    EXPECT_LT(silhouette_disagreement(s, g), 0.04);
}

TEST(RasterVsPath, AovsAreConsistent) {
    const scene::Scene s = lit_scene();
    IAT_REQUIRE_GL(s);
    const scene::FrameGeometry g = test::small_tree(100);
    image::Film f;
    render::RasterRenderer raster(s, render::raster_options(s.render));
    raster.render(g, 0, f);
    int sky = 0, full = 0;
    for (std::size_t i = 0; i < f.pixel_count(); ++i) {
        const float a = f.beauty[i].a;
        EXPECT_TRUE(a == 0.0f || a == 0.25f || a == 0.5f || a == 0.75f || a == 1.0f) << a;
        EXPECT_EQ(f.sample_count[i], 4.0f);
        if (a == 0.0f) {
            ++sky;
            EXPECT_TRUE(std::isinf(f.depth[i]));
            EXPECT_EQ(f.normal[i], Vec3f(0.0f));
        } else if (a == 1.0f) {
            ++full;
            EXPECT_GT(f.depth[i], 2.0f);  // the tree is ~4 m away
            EXPECT_LT(f.depth[i], 6.0f);
            EXPECT_NEAR(glm::length(f.normal[i]), 1.0f, 1e-3f);
        }
    }
    EXPECT_GT(sky, 100);
    EXPECT_GT(full, 100);
}

TEST(RasterVsPath, MetadataSharesTheCameraAndNamesTheDevice) {
    const scene::Scene s = lit_scene();
    IAT_REQUIRE_GL(s);
    render::RasterRenderer raster(s, render::raster_options(s.render));
    image::Film f;
    const render::RasterStats st = raster.render(test::small_tree(10), 3, f);
    const image::ExrMetadata md = raster.metadata(3, st);
    const image::ExrMetadata path_md = render::PathRenderer(s).metadata(3, {});
    EXPECT_EQ(md.world_to_ndc, path_md.world_to_ndc);
    EXPECT_EQ(md.world_to_camera, path_md.world_to_camera);
    auto attr = [](const image::ExrMetadata& m, const std::string& k) {
        for (const auto& [key, value] : m.extra)
            if (key == k) return value;
        return std::string("<absent>");
    };
    EXPECT_EQ(attr(md, "renderer"), "raster");
    EXPECT_EQ(attr(path_md, "renderer"), "path");
    EXPECT_EQ(attr(md, "glDevice"), "llvmpipe");
    EXPECT_NE(attr(md, "glRenderer").find("llvmpipe"), std::string::npos);
    EXPECT_EQ(attr(md, "glRenderer"), raster.gl_renderer());
    EXPECT_EQ(md.frame, 3);
}

TEST(RasterVsPath, BadOptionsAreInputErrors) {
    const scene::Scene s = lit_scene();
    auto kind_of = [&](render::RasterOptions o) {
        try {
            render::RasterRenderer r(s, o);
        } catch (const Error& e) {
            return e.kind();
        }
        return ErrorKind::Internal;  // no error is a failure below
    };
    // Backend and device names are closed vocabularies (scene.h name tables): a bad name cannot
    // reach the renderer; the scene reader and the CLI refuse it (raster_cli_test).
    EXPECT_FALSE(enum_from_name<scene::GlBackend>("wayland"));
    EXPECT_FALSE(enum_from_name<scene::GlDevice>("gpu"));
    render::RasterOptions o;
    o.msaa = 3;
    EXPECT_EQ(kind_of(o), ErrorKind::Input);
    o = {};
    o.shadow_map = 7;
    EXPECT_EQ(kind_of(o), ErrorKind::Input);
}

}  // namespace
}  // namespace iamatree
