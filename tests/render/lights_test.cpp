// Sun and sky sampling: densities integrate to one, estimates of ∫L dω match, environments load.
#include "render/path/lights.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "support/test_support.h"

namespace iamatree::render {
namespace {

// E[L(ω)/pdf(ω)] over sky samples = ∫ L dω; pdf() agrees with sample().
Vec3 integrate(const Sky& sky, int n) {
    Rng rng = Rng::for_key(5, RngPurpose::Test);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < n; ++i) {
        const LightSample s = sky.sample({rng.uniform_float(), rng.uniform_float()});
        if (!(s.pdf > 0.0f)) continue;
        EXPECT_EQ(sky.pdf(s.wi), s.pdf);  // MIS needs the same density from both routes
        sum += glm::dvec3(s.radiance) / static_cast<double>(s.pdf);
    }
    return sum / static_cast<double>(n);
}

TEST(Sky, ConstantAndGradientIntegrateAnalytically) {
    scene::Sky c;
    c.type = scene::SkyType::Constant;
    c.constant = {0.5, 1.0, 2.0};
    const Vec3 ic = integrate(Sky(c), 20000);
    EXPECT_NEAR(ic.x, 0.5 * 4.0 * kPi, 0.01 * 0.5 * 4 * kPi);
    EXPECT_NEAR(ic.z, 2.0 * 4.0 * kPi, 0.01 * 2.0 * 4 * kPi);
    // Gradient: ∫ over the upper hemisphere of h + (z - h)·sinε = 2π h + π (z - h); lower half = 2π
    // g.
    scene::Sky g;
    g.type = scene::SkyType::Gradient;
    g.zenith = {1.0, 1.0, 1.0};
    g.horizon = {0.2, 0.2, 0.2};
    g.ground = {0.1, 0.1, 0.1};
    const double expected = 2 * kPi * 0.2 + kPi * 0.8 + 2 * kPi * 0.1;
    EXPECT_NEAR(integrate(Sky(g), 40000).y, expected, 0.01 * expected);
    // With a ground plane the lower half is left to BSDF sampling: pdf 0 there.
    const Sky above(g, true);
    EXPECT_EQ(above.pdf(Vec3f(0.0f, 0.6f, -0.8f)), 0.0f);
    EXPECT_NEAR(integrate(above, 40000).y, 2 * kPi * 0.2 + kPi * 0.8, 0.01 * expected);
}

TEST(Sky, EnvironmentMapIsReadAndImportanceSampled) {
    // 16×8 equirect: a bright band in the row just above the horizon.
    const int w = 16, h = 8;
    std::vector<float> px(static_cast<std::size_t>(w * h * 3), 0.25f);
    for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) px[static_cast<std::size_t>((3 * w + x) * 3 + c)] = 8.0f;
    const auto path = test::temp_dir() / "env.exr";
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
    scene::Sky e;
    e.type = scene::SkyType::Environment;
    e.environment = path.string();
    e.intensity = 2.0;
    const Sky sky(e);
    EXPECT_FLOAT_EQ(sky.radiance(Vec3f(0.0f, 0.0f, 1.0f)).r, 0.5f);  // zenith row, × intensity
    // Row 3 spans θ ∈ [67.5°, 90°], its centre row of texels at θ = 78.75° (elevation 11.25°).
    auto at_elevation = [&](float deg) {
        const float el = glm::radians(deg);
        return sky.radiance(Vec3f(std::cos(el), 0.0f, std::sin(el))).g;
    };
    EXPECT_NEAR(at_elevation(11.25f), 16.0f, 1e-4f);
    // Bilinear: half-way between the centres of rows 3 and 4 (the horizon) is the mean.
    EXPECT_NEAR(at_elevation(0.0f), 0.5f * (16.0f + 0.5f), 1e-3f);
    EXPECT_NEAR(at_elevation(-11.25f), 0.5f, 1e-4f);
    // ∫ L dω by quadrature of radiance() over the sphere; the importance-sampled estimate agrees.
    double expected = 0.0;
    const int nt = 720, np = 360;
    for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
            const double th = kPi * (i + 0.5) / nt, ph = 2 * kPi * (j + 0.5) / np;
            const Vec3f d(static_cast<float>(std::sin(th) * std::cos(ph)),
                          static_cast<float>(std::sin(th) * std::sin(ph)),
                          static_cast<float>(std::cos(th)));
            expected += sky.radiance(d).x * std::sin(th) * (kPi / nt) * (2 * kPi / np);
        }
    EXPECT_NEAR(integrate(sky, 40000).x, expected, 0.01 * expected);
    e.environment = (test::temp_dir() / "missing.exr").string();
    EXPECT_THROW(Sky{e}, Error);
}

TEST(Sun, ConeSamplesStayInTheDisc) {
    scene::Sun d;
    d.direction = glm::normalize(Vec3(0.3, 0.2, 0.9));
    d.angular_diameter_deg = 2.0;
    d.irradiance = {3.0, 3.0, 3.0};
    const Sun sun(d);
    Rng rng = Rng::for_key(9, RngPurpose::Test);
    for (int i = 0; i < 1000; ++i) {
        const LightSample s = sun.sample({rng.uniform_float(), rng.uniform_float()});
        EXPECT_TRUE(sun.contains(s.wi));
        EXPECT_NEAR(glm::length(s.wi), 1.0f, 1e-5f);
    }
    // Facing plane: ∫ L cosθ dω = L π sin²(d/2) = E.
    const double half = glm::radians(1.0);
    EXPECT_NEAR(sun.radiance(Vec3f(d.direction)).r * kPi * std::sin(half) * std::sin(half), 3.0,
                1e-4);
    scene::Sun bad = d;
    bad.angular_diameter_deg = 0.0;
    EXPECT_THROW(Sun{bad}, Error);
}

}  // namespace
}  // namespace iamatree::render
