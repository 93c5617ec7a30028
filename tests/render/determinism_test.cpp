// 1 thread vs 2 threads (and run twice) give bit-identical films and EXR files.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "image/exr_writer.h"
#include "render/path/renderer.h"
#include "render_fixtures.h"
#include "support/test_support.h"

namespace iamatree::render {
namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalExr) {
    const scene::FrameGeometry g = test::small_tree(400);
    scene::Scene s = test::base_scene(48, 32, 4);
    s.ground.enabled = true;
    s.sun.enabled = true;
    s.sky.type = scene::SkyType::Gradient;
    s.render.filter = image::FilterKind::BlackmanHarris;
    s.render.filter_radius_px = 1.5;
    std::string files[3];
    const int threads[3] = {1, 2, 2};
    const auto dir = test::temp_dir();
    for (int k = 0; k < 3; ++k) {
        s.render.threads = threads[k];
        PathRenderer r(s);
        image::Film f;
        RenderStats st = r.render(g, 5, f);
        st.render_s = 1.0;  // wall time differs run to run; everything else must not
        image::ExrMetadata md = r.metadata(5, st);
        const auto path = dir / ("det" + std::to_string(k) + ".exr");
        image::write_exr(f, path, md);
        files[k] = slurp(path);
        ASSERT_FALSE(files[k].empty());
    }
    EXPECT_TRUE(files[0] == files[1]) << "1 thread vs 2 threads differ";
    EXPECT_TRUE(files[1] == files[2]) << "two runs differ";
}

TEST(Determinism, NewNoisePatternPerFrameUnlessLocked) {
    const scene::FrameGeometry g = test::small_tree(50);
    scene::Scene s = test::base_scene(16, 12, 2);
    s.sky.type = scene::SkyType::Gradient;
    s.ground.enabled = true;
    image::Film a, b, c, d;
    PathRenderer(s).render(g, 1, a);
    PathRenderer(s).render(g, 2, b);
    EXPECT_NE(std::memcmp(a.beauty.data(), b.beauty.data(), a.beauty.size() * sizeof(Vec4f)), 0);
    s.render.lock_seed = true;
    PathRenderer(s).render(g, 1, c);
    PathRenderer(s).render(g, 2, d);
    EXPECT_EQ(std::memcmp(c.beauty.data(), d.beauty.data(), c.beauty.size() * sizeof(Vec4f)), 0);
}

}  // namespace
}  // namespace iamatree::render
