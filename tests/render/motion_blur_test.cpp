// Motion blur in the path tracer: a moving cylinder's coverage profile against the analytic
// smear of its silhouette over the shutter (box and triangle curves), a moving leaf keeps its
// area and stretches by its displacement, and blurred renders are identical for 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "render/path/renderer.h"
#include "render/path/shutter.h"
#include "render_fixtures.h"

namespace iamatree::render {
namespace {

constexpr int kW = 160, kH = 16;
constexpr double kDistance = 10.0, kRadius = 0.2, kTravel = 1.2;
// Vertical fov such that the film spans x in [-1.5, 1.5] m at the cylinder's distance.
const double kFovDeg = 2.0 * std::atan(1.5 / kDistance * kH / kW) * 180.0 / kPi;

// Camera on -Y looking at the origin; a vertical cylinder (the trunk) of radius kRadius moving
// along +X from x = -kTravel/2 (shutter open) to +kTravel/2 (close).
scene::Scene cylinder_scene(scene::ShutterCurve curve, int spp) {
    scene::Scene s = test::base_scene(kW, kH, spp);
    s.camera.position = {0.0, -kDistance, 0.0};
    s.camera.look_at = {0.0, 0.0, 0.0};
    s.camera.fov_deg = kFovDeg;
    s.camera.shutter = 1.0;
    s.camera.shutter_curve = curve;
    s.render.max_depth = 1;
    return s;
}

scene::TreeGeometry cylinder_at(float x) {
    scene::TreeGeometry t;
    t.trunk.p0 = {x, 0.0f, -3.0f};
    t.trunk.p1 = {x, 0.0f, 3.0f};
    t.trunk.r0 = t.trunk.r1 = static_cast<float>(kRadius);
    return t;
}

scene::FrameGeometry moving_cylinder() {
    scene::FrameGeometry g;
    g.time_s = 1.0;
    g.shutter_open_s = 0.98;
    g.shutter_close_s = 1.02;
    g.trees = {cylinder_at(0.0f)};
    g.tree_steps = {{cylinder_at(static_cast<float>(-0.5 * kTravel))},
                    {cylinder_at(static_cast<float>(0.5 * kTravel))}};
    return g;
}

// Film x (pixels) of the view ray at angle a from the view axis in the horizontal plane.
double film_x(double angle) {
    const double aspect = static_cast<double>(kW) / kH;
    const double half = std::tan(kFovDeg * kPi / 360.0) * aspect;
    return (std::tan(angle) / half + 1.0) * 0.5 * kW;
}

// The expected coverage of pixel column px: the fraction of (pixel width × shutter time,
// weighted by the curve's density) in which the film point lies inside the silhouette of the
// cylinder centred at x(t) = travel (t - 1/2): seen from distance d, its edges are at the angles
// atan(x/d) ± asin(r / sqrt(x² + d²)).
double expected_coverage(int px, scene::ShutterCurve curve) {
    constexpr int kSub = 64, kTimes = 2000;
    double covered = 0.0, weight = 0.0;
    for (int it = 0; it < kTimes; ++it) {
        const double t = (it + 0.5) / kTimes;
        const double w = curve == scene::ShutterCurve::Box ? 1.0 : 4.0 * std::min(t, 1.0 - t);
        const double x = kTravel * (t - 0.5);
        const double centre = std::atan(x / kDistance);
        const double half = std::asin(kRadius / std::sqrt(x * x + kDistance * kDistance));
        const double x0 = film_x(centre - half), x1 = film_x(centre + half);
        for (int is = 0; is < kSub; ++is) {
            const double fx = px + (is + 0.5) / kSub;
            covered += w * (fx >= x0 && fx <= x1 ? 1.0 : 0.0);
            weight += w;
        }
    }
    return covered / weight;
}

// Coverage (alpha) of each column, averaged over the rows.
std::vector<double> column_coverage(const image::Film& f) {
    std::vector<double> c(kW, 0.0);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) c[static_cast<std::size_t>(x)] += f.beauty[f.index(x, y)].a;
    for (double& v : c) v /= kH;
    return c;
}

// rendered_curve != curve: a sabotage check that the bounds below can fail.
double smear_error(scene::ShutterCurve curve, scene::ShutterCurve rendered_curve) {
    PathRenderer r(cylinder_scene(rendered_curve, 256));
    image::Film f;
    r.render(moving_cylinder(), 25, f);
    const std::vector<double> measured = column_coverage(f);
    double worst = 0.0;
    for (int x = 0; x < kW; ++x)
        worst = std::max(
            worst, std::fabs(measured[static_cast<std::size_t>(x)] - expected_coverage(x, curve)));
    return worst;
}

void expect_smear(scene::ShutterCurve curve) {
    PathRenderer r(cylinder_scene(curve, 256));
    image::Film f;
    r.render(moving_cylinder(), 25, f);
    const std::vector<double> measured = column_coverage(f);
    double worst = 0.0, sum = 0.0, plateau = 0.0;
    for (int x = 0; x < kW; ++x) {
        const double e = expected_coverage(x, curve);
        const double d = std::fabs(measured[static_cast<std::size_t>(x)] - e);
        worst = std::max(worst, d);
        sum += d;
        if (x == kW / 2) plateau = e;
    }
    // Measured: max 0.0024-0.0034, mean 0.0004 (256 stratified samples × 16 rows); a missing
    // or wrongly mapped shutter (sharp cylinder, half the travel, a box in place of the
    // triangle) misses them by 0.2 or more somewhere.
    std::printf(
        "%s shutter: coverage profile vs analytic smear: max |error| %.4f, mean %.4f, "
        "centre %.3f\n",
        std::string(enum_name(curve)).c_str(), worst, sum / kW, plateau);
    EXPECT_LT(worst, 0.02) << "profile far from the analytic smear";
    EXPECT_LT(sum / kW, 0.003);
    EXPECT_GT(plateau, 0.1);  // the middle is partly covered, neither 0 nor 1 as a sharp frame
    EXPECT_LT(plateau, 0.9);
}

TEST(MotionBlur, MovingCylinderMatchesTheAnalyticBoxSmear) {
    expect_smear(scene::ShutterCurve::Box);
}

TEST(MotionBlur, MovingCylinderMatchesTheAnalyticTriangleSmear) {
    expect_smear(scene::ShutterCurve::Triangle);
}

TEST(MotionBlur, TheSmearBoundFailsForTheWrongCurve) {
    const double e = smear_error(scene::ShutterCurve::Box, scene::ShutterCurve::Triangle);
    std::printf("triangle render against the box smear: max |error| %.4f\n", e);
    EXPECT_GT(e, 0.1);
}

TEST(MotionBlur, ShutterCurvesMapUniformSamplesIntoTheInterval) {
    // Triangle: the CDF 2t² (t <= 1/2) inverted; both curves monotone, 0 -> 0, 1/2 -> 1/2.
    EXPECT_FLOAT_EQ(shutter_instant(scene::ShutterCurve::Triangle, 0.0f), 0.0f);
    EXPECT_FLOAT_EQ(shutter_instant(scene::ShutterCurve::Triangle, 0.5f), 0.5f);
    EXPECT_FLOAT_EQ(shutter_instant(scene::ShutterCurve::Triangle, 0.125f), 0.25f);
    EXPECT_FLOAT_EQ(shutter_instant(scene::ShutterCurve::Triangle, 0.875f), 0.75f);
    EXPECT_FLOAT_EQ(shutter_instant(scene::ShutterCurve::Box, 0.3f), 0.3f);
}

// A leaf billboard moving sideways: a box shutter translates its coverage, so the summed alpha
// (its area in pixels) is unchanged and its horizontal extent grows by the displacement.
TEST(MotionBlur, MovingLeafKeepsItsAreaAndStretchesByItsTravel) {
    scene::Scene s = cylinder_scene(scene::ShutterCurve::Box, 64);
    s.render.width = 120;
    s.render.height = 60;
    s.camera.fov_deg = 10.0;
    scene::FrameGeometry g;
    g.time_s = 2.0;
    scene::LeafGeometry leaf;
    leaf.position = {0.0f, 0.0f, 0.0f};
    leaf.velocity = {15.0f, 0.0f, 0.0f};  // 0.6 m over the 0.04 s shutter
    leaf.size = 0.5f;
    g.leaves = {leaf};
    auto render = [&](bool blurred) {
        scene::FrameGeometry frame = g;
        if (blurred) {
            frame.shutter_open_s = 1.98;
            frame.shutter_close_s = 2.02;
        }
        image::Film f;
        PathRenderer(s).render(frame, 3, f);
        double area = 0.0;
        int x0 = s.render.width, x1 = -1;
        for (int y = 0; y < s.render.height; ++y)
            for (int x = 0; x < s.render.width; ++x) {
                const float a = f.beauty[f.index(x, y)].a;
                area += a;
                if (a > 0.0f) x0 = std::min(x0, x), x1 = std::max(x1, x);
            }
        return std::pair<double, int>{area, x1 - x0 + 1};
    };
    const auto [sharp_area, sharp_width] = render(false);
    const auto [blur_area, blur_width] = render(true);
    ASSERT_GT(sharp_area, 50.0);
    EXPECT_NEAR(blur_area / sharp_area, 1.0, 0.03);
    // 0.6 m at 10 m with a 10° vertical fov over 60 rows: 0.6 / (2 · 10 · tan 5°) · 60 px.
    const double travel_px = 0.6 / (2.0 * kDistance * std::tan(5.0 * kPi / 180.0)) * 60.0;
    EXPECT_NEAR(blur_width - sharp_width, travel_px, 3.0);
}

TEST(MotionBlur, OneAndTwoThreadsGiveIdenticalBlurredFilms) {
    scene::FrameGeometry g = test::small_tree(300);
    g.time_s = 4.0;
    g.shutter_open_s = 3.99;
    g.shutter_close_s = 4.01;
    scene::FrameGeometry moved = g;
    for (auto& b : moved.trees[0].branches) b.p1 += Vec3f(0.2f, 0.0f, 0.1f);
    g.tree_steps = {g.trees, moved.trees};
    scene::Scene s = test::base_scene(48, 32, 8);
    s.sun.enabled = true;
    s.ground.enabled = true;
    s.sky.type = scene::SkyType::Gradient;
    image::Film films[2];
    for (int k = 0; k < 2; ++k) {
        s.render.threads = k + 1;
        PathRenderer(s).render(g, 7, films[k]);
    }
    ASSERT_EQ(films[0].beauty.size(), films[1].beauty.size());
    EXPECT_EQ(std::memcmp(films[0].beauty.data(), films[1].beauty.data(),
                          films[0].beauty.size() * sizeof(Vec4f)),
              0);
    // And the blur is there: the same frame without motion differs.
    scene::FrameGeometry still = g;
    still.tree_steps.clear();
    still.shutter_open_s = still.shutter_close_s = 0.0;
    image::Film sharp;
    PathRenderer(s).render(still, 7, sharp);
    EXPECT_NE(std::memcmp(sharp.beauty.data(), films[0].beauty.data(),
                          sharp.beauty.size() * sizeof(Vec4f)),
              0);
}

}  // namespace
}  // namespace iamatree::render
