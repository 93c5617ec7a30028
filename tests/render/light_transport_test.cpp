// Analytic light-transport checks: furnace, sun on a plane, light additivity, MIS vs non-MIS.
#include <gtest/gtest.h>

#include <cmath>

#include "render/path/renderer.h"
#include "render_fixtures.h"

namespace iamatree::render {
namespace {

TEST(LightTransport, WhiteFurnaceRendersTheSkyValue) {
    // Albedo-1 diffuse trunk/branches and albedo-1 leaves (reflect + transmit) under a uniform
    // sky of radiance 0.7: every pixel must come out 0.7 (energy neither lost nor created).
    scene::Scene s = test::base_scene(32, 24, 32);
    s.sky.constant = {0.7, 0.7, 0.7};
    s.render.max_depth = 64;
    s.materials.push_back(test::material("bark", {1.0, 1.0, 1.0}));
    scene::Material leaf = test::material("leaf", {1.0, 1.0, 1.0});
    leaf.geometry_thin_walled = true;
    leaf.transmission_weight = 0.4;
    s.materials.push_back(leaf);
    scene::FrameGeometry g = test::small_tree(200);
    for (auto& l : g.leaves) l.albedo = {1.0f, 1.0f, 1.0f};
    PathRenderer r(s);
    image::Film film;
    const RenderStats st = r.render(g, 0, film);
    EXPECT_EQ(st.nonfinite_samples, 0u);
    double covered = 0.0;
    for (const auto& p : film.beauty) {
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(p[c], 0.7, 0.7 * 0.2);  // per pixel: noise of alpha edges at 32 spp
        covered += p.a;
    }
    EXPECT_GT(covered, 10.0);  // the tree is actually in view
    EXPECT_NEAR(test::mean_channel(film, 1), 0.7, 0.7 * 0.005);
}

TEST(LightTransport, DiffusePlaneUnderTheSunMatchesLambert) {
    // L = E cosθ ρ / π for a plane of albedo ρ lit by a sun at zenith angle θ, black sky.
    for (double theta_deg : {0.0, 35.0, 70.0}) {
        scene::Scene s = test::base_scene(24, 16, 4);
        s.camera.position = {0.0, -3.0, 2.0};
        s.camera.look_at = {0.0, 0.0, 0.0};
        s.ground.enabled = true;
        s.ground.size = 100.0;
        s.materials.push_back(test::material("ground", {0.5, 0.5, 0.5}));
        const double th = theta_deg * kPi / 180.0;
        s.sun.enabled = true;
        s.sun.direction = {std::sin(th), 0.3 * std::sin(th), std::cos(th)};
        s.sun.direction = glm::normalize(s.sun.direction);
        s.sun.irradiance = {3.0, 2.0, 1.0};
        PathRenderer r(s);
        image::Film film;
        r.render(scene::FrameGeometry{}, 0, film);
        const double cos_t = s.sun.direction.z;
        for (int c = 0; c < 3; ++c) {
            const double expected = s.sun.irradiance[c] * cos_t * 0.5 / kPi;
            // Per pixel: only the cosine varies over the 0.53° disc (±1.3% at 70°); the mean is
            // exact.
            for (const auto& p : film.beauty)
                EXPECT_NEAR(p[c], expected, 3e-2 * expected) << theta_deg;
            EXPECT_NEAR(test::mean_channel(film, c), expected, 1e-3 * expected) << theta_deg;
        }
    }
}

scene::Scene lit_tree_scene() {
    scene::Scene s = test::base_scene(32, 24, 8);
    s.ground.enabled = true;
    s.sun.enabled = true;
    s.sun.direction = glm::normalize(Vec3(0.4, -0.5, 0.75));
    s.sun.irradiance = {4.0, 3.8, 3.5};
    s.sky.type = scene::SkyType::Gradient;
    s.materials.push_back(test::material("ground", {0.3, 0.3, 0.25}));
    scene::Material bark = test::material("bark", {0.2, 0.12, 0.08});
    bark.specular_weight = 0.6;
    bark.specular_roughness = 0.4;
    s.materials.push_back(bark);
    scene::Material leaf = test::material("leaf", {0.3, 0.5, 0.1});
    leaf.geometry_thin_walled = true;
    leaf.transmission_weight = 0.3;
    s.materials.push_back(leaf);
    return s;
}

TEST(LightTransport, SkyOnlyPlusSunOnlyEqualsFull) {
    const scene::FrameGeometry g = test::small_tree(300);
    scene::Scene full = lit_tree_scene();
    scene::Scene sun_only = full, sky_only = full;
    sun_only.sky.intensity = 0.0;
    sky_only.sun.enabled = false;
    image::Film f_full, f_sun, f_sky;
    PathRenderer(full).render(g, 3, f_full);
    PathRenderer(sun_only).render(g, 3, f_sun);
    PathRenderer(sky_only).render(g, 3, f_sky);
    for (std::size_t i = 0; i < f_full.beauty.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const float sum = f_sun.beauty[i][c] + f_sky.beauty[i][c];
            ASSERT_NEAR(f_full.beauty[i][c], sum, 1e-4f * (1.0f + sum)) << "pixel " << i;
        }
}

TEST(LightTransport, MisAndNonMisAgreeInTheMean) {
    // Large sun (20°) so even BSDF-only sampling finds it; the three estimators must agree.
    const scene::FrameGeometry g = test::small_tree(300);
    scene::Scene s = lit_tree_scene();
    s.render.width = 24;
    s.render.height = 18;
    s.render.spp = 128;
    s.sun.angular_diameter_deg = 20.0;
    // The fourth: MIS with the sky also sampled by NEE (the default leaves a gradient sky to
    // BSDF sampling alone; SkySampling::Auto).
    double mean[4][3];
    const LightSampling modes[4] = {LightSampling::Mis, LightSampling::NeeOnly,
                                    LightSampling::BsdfOnly, LightSampling::Mis};
    for (int m = 0; m < 4; ++m) {
        RendererOptions o;
        o.light_sampling = modes[m];
        if (m == 3) o.sky_sampling = SkySampling::Nee;
        image::Film f;
        PathRenderer(s, o).render(g, 0, f);
        for (int c = 0; c < 3; ++c) mean[m][c] = test::mean_channel(f, c);
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(mean[1][c], mean[0][c], 0.02 * mean[0][c]) << "NEE-only, channel " << c;
        EXPECT_NEAR(mean[2][c], mean[0][c], 0.03 * mean[0][c]) << "BSDF-only, channel " << c;
        EXPECT_NEAR(mean[3][c], mean[0][c], 0.02 * mean[0][c]) << "MIS with sky NEE, channel " << c;
    }
}

}  // namespace
}  // namespace iamatree::render
