// Adaptive sampling (render.noise_threshold, render.min_spp; render/path/adaptive_sampling.h):
// off is the fixed-spp render bit for bit, the stopping decisions do not depend on the thread
// count, and the sample count AOV spends samples where the noise is.
#include "render/path/adaptive_sampling.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/error.h"
#include "render/path/renderer.h"
#include "render_fixtures.h"

namespace iamatree::render {
namespace {

// Sun, gradient sky, ground and a tree of 300 leaves: flat sky above, noisy leaves below.
scene::Scene lit_scene(int spp) {
    scene::Scene s = test::base_scene(48, 36, spp);
    s.sun.enabled = true;
    s.sky.type = scene::SkyType::Gradient;
    s.ground.enabled = true;
    s.render.filter = image::FilterKind::BlackmanHarris;
    s.render.filter_radius_px = 1.5;
    return s;
}

image::Film render(const scene::Scene& s, const scene::FrameGeometry& g,
                   RenderStats* st = nullptr) {
    PathRenderer r(s);
    image::Film f;
    const RenderStats stats = r.render(g, 3, f);
    if (st) *st = stats;
    return f;
}

bool same_film(const image::Film& a, const image::Film& b) {
    auto same = [](const auto& x, const auto& y) {
        return x.size() == y.size() &&
               std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
    };
    return same(a.beauty, b.beauty) && same(a.albedo, b.albedo) && same(a.normal, b.normal) &&
           same(a.depth, b.depth) && same(a.sample_count, b.sample_count);
}

TEST(AdaptiveSampling, ThresholdZeroIsTheFixedSppRender) {
    const scene::FrameGeometry g = test::small_tree(300);
    scene::Scene s = lit_scene(20);
    const image::Film fixed = render(s, g);
    s.render.noise_threshold = 0.0;
    s.render.min_spp = 4;  // ignored while the threshold is 0
    RenderStats st;
    const image::Film off = render(s, g, &st);
    EXPECT_TRUE(same_film(fixed, off));
    EXPECT_EQ(st.samples, 20u * 48u * 36u);
    EXPECT_DOUBLE_EQ(st.mean_spp, 20.0);
}

TEST(AdaptiveSampling, UnreachableThresholdTakesExactlyTheFixedSamples) {
    // No pixel here is black, so with a threshold no pixel can meet every pixel takes all spp
    // samples, in the same packets and order: the film is the fixed render's bit for bit.
    const scene::FrameGeometry g = test::small_tree(300);
    scene::Scene s = lit_scene(20);
    const image::Film fixed = render(s, g);
    s.render.noise_threshold = 1e-12;
    s.render.min_spp = 3;  // the first check is at the end of the first 8-sample packet
    const image::Film adaptive = render(s, g);
    EXPECT_TRUE(same_film(fixed, adaptive));
}

TEST(AdaptiveSampling, SameStoppingDecisionsForAnyThreadCount) {
    const scene::FrameGeometry g = test::small_tree(300);
    scene::Scene s = lit_scene(64);
    s.render.noise_threshold = 0.02;
    s.render.min_spp = 8;
    s.render.threads = 1;
    const image::Film one = render(s, g);
    s.render.threads = 2;
    const image::Film two = render(s, g);
    EXPECT_TRUE(same_film(one, two));
}

TEST(AdaptiveSampling, SampleCountIsWithinBoundsAndLowerOnSkyThanOnLeaves) {
    const scene::FrameGeometry g = test::small_tree(300);
    scene::Scene s = lit_scene(128);
    s.render.noise_threshold = 0.02;
    s.render.min_spp = 8;
    RenderStats st;
    const image::Film f = render(s, g, &st);
    double sky = 0.0, covered = 0.0;
    int sky_n = 0, covered_n = 0;
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < f.pixel_count(); ++i) {
        const float n = f.sample_count[i];

        ASSERT_GE(n, 8.0f);
        ASSERT_LE(n, 128.0f);
        total += static_cast<std::uint64_t>(n);
        // Above the horizon (row 17 of 36, where the sky's radiance jumps to the colour under
        // the horizon) the sky pixels (alpha 0) are flat; pixels fully covered by the tree or
        // the ground have alpha 1.
        if (f.beauty[i].a == 0.0f && i / 48 < 17) {
            sky += n;
            ++sky_n;
        } else if (f.beauty[i].a == 1.0f) {
            covered += n;
            ++covered_n;
        }
    }
    EXPECT_EQ(total, st.samples);  // no non-finite samples in this scene
    ASSERT_GT(sky_n, 50);
    ASSERT_GT(covered_n, 50);
    EXPECT_EQ(sky / sky_n, 8.0) << "the gradient sky has (almost) no variance";
    EXPECT_GT(covered / covered_n, 2.0 * sky / sky_n);
    EXPECT_LT(st.mean_spp, 0.75 * 128.0);
}

TEST(AdaptiveSampling, AutoMinSppAndBadValues) {
    EXPECT_EQ(resolve_min_spp(0, 64), kAutoMinSpp);
    EXPECT_EQ(resolve_min_spp(0, 4), 4);
    EXPECT_EQ(resolve_min_spp(5, 64), 5);
    scene::Scene s = lit_scene(16);
    s.render.min_spp = 17;
    EXPECT_THROW(PathRenderer{s}, Error);
    s.render.min_spp = 0;
    s.render.noise_threshold = -0.1;
    EXPECT_THROW(PathRenderer{s}, Error);
}

TEST(AdaptiveSampling, ConvergenceRule) {
    PixelConvergence black;
    for (int i = 0; i < 4; ++i) black.add(Vec3f(0.0f));
    EXPECT_TRUE(black.converged(0.01));  // no variance, nothing left to estimate
    PixelConvergence one;
    one.add(Vec3f(1.0f));
    EXPECT_FALSE(one.converged(0.5));  // one sample has no variance estimate
    // Luminances 0 and 2 alternating: mean 1, sample variance n/(n-1), standard error ~1/sqrt(n).
    PixelConvergence noisy;
    for (int i = 0; i < 100; ++i) noisy.add(Vec3f(i % 2 ? 2.0f : 0.0f));
    EXPECT_TRUE(noisy.converged(0.11));
    EXPECT_FALSE(noisy.converged(0.09));
    // A dark pixel, 0 and 0.08 alternating: mean 0.04, standard error ~0.00402 = 10 % of the
    // mean, against threshold × sqrt(0.04) = 0.2 × threshold.
    PixelConvergence dark;
    for (int i = 0; i < 100; ++i) dark.add(Vec3f(i % 2 ? 0.08f : 0.0f));
    EXPECT_TRUE(dark.converged(0.0205));
    EXPECT_FALSE(dark.converged(0.0195));
}

}  // namespace
}  // namespace iamatree::render
